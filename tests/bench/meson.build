# Benchmarks: built, not registered as tests. Run e.g.
#   build/tests/bench/bench_eval            (4M samples, OpenSubdiv level 3)
#   build/tests/bench/bench_deform          (per-frame update vs OpenSubdiv)
if have_cpp
  bench_args = have_osd ? ['-DCCS_HAVE_OSD=1'] : []
  bench_eval = executable('bench_eval', 'bench_eval.cpp',
    cpp_args: bench_args,
    include_directories: test_inc,
    dependencies: test_dep + (have_osd ? [osd_dep] : []),
    build_by_default: true)
  # build/tests/bench/bench_sample_set [samples]: where a prepared sample
  # set's time goes (grouping, the scatter to the caller's order).
  bench_sample_set = executable('bench_sample_set', 'bench_sample_set.cpp',
    include_directories: test_inc,
    dependencies: test_dep,
    build_by_default: true)
endif
# build/tests/bench/bench_deform [passes] [osd_isolation_level]: the per-frame
# cost of a deforming mesh: ccs_surface_update against a full build and
# OpenSubdiv's stencil evaluation (only with OpenSubdiv).
if have_cpp and have_osd
  bench_deform = executable('bench_deform', 'bench_deform.cpp',
    cpp_args: ['-DCCS_HAVE_OSD=1'] + (build_opencl ? ['-DCCS_HAVE_CL=1'] : []),
    include_directories: test_inc,
    dependencies: test_dep + [osd_dep, dependency('threads')] + (build_opencl ? [ccsmooth_cl_dep] : []),
    build_by_default: true)
endif
subdir('cl')
# build/tests/bench/bench_boundary [samples] [edge-only]: boundary patches
# against interior ones in one open mesh.
bench_boundary = executable('bench_boundary', 'bench_boundary.c',
  dependencies: ccsmooth_dep,
  build_by_default: true)
# build/tests/bench/bench_creases [samples]: infinitely sharp crease patches
# (lines, darts, through extraordinary vertices, corners) against interior
# ones in one closed mesh; surface bytes per crease.
bench_creases = executable('bench_creases', 'bench_creases.c',
  dependencies: ccsmooth_dep,
  build_by_default: true)
# build/tests/bench/bench_gather [mb] [bytes] [threads]: the machine's rate
# of random block reads, the bound the two evaluators' random samples meet.
bench_gather = executable('bench_gather', 'bench_gather.c',
  dependencies: dependency('threads'),
  build_by_default: true)
