# OpenCL benchmark (built, not a test): build-cl/tests/bench/cl/bench_cl [samples] [osd_level]
if build_opencl and have_cpp
  bench_cl_args = []
  bench_cl_deps = [ccsmooth_cl_dep, libm]
  if have_osd
    bench_cl_args += ['-DCCS_HAVE_OSD=1']
    bench_cl_deps += [osd_dep]
    omp_dep = dependency('openmp', language: 'cpp', required: false)
    if omp_dep.found() and cxx.has_header('opensubdiv/osd/ompEvaluator.h')
      bench_cl_args += ['-DCCS_HAVE_OMP=1']
      bench_cl_deps += [omp_dep]
    endif
  endif
  bench_cl = executable('bench_cl', 'bench_cl.cpp',
    cpp_args: bench_cl_args,
    include_directories: test_inc,
    dependencies: bench_cl_deps,
    build_by_default: true)
endif
