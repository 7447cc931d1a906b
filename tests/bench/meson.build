# Benchmarks: built, not registered as tests. Run e.g.
#   build/tests/bench/bench_eval            (4M samples, OpenSubdiv level 3)
if have_cpp
  bench_args = have_osd ? ['-DCCS_HAVE_OSD=1'] : []
  bench_eval = executable('bench_eval', 'bench_eval.cpp',
    cpp_args: bench_args,
    include_directories: test_inc,
    dependencies: test_dep + (have_osd ? [osd_dep] : []),
    build_by_default: true)
endif
subdir('cl')
# build/tests/bench/bench_boundary [samples] [edge-only]: boundary patches
# against interior ones in one open mesh.
bench_boundary = executable('bench_boundary', 'bench_boundary.c',
  dependencies: ccsmooth_dep,
  build_by_default: true)
# build/tests/bench/bench_gather [mb] [bytes] [threads]: the machine's rate
# of random block reads, the bound the two evaluators' random samples meet.
bench_gather = executable('bench_gather', 'bench_gather.c',
  dependencies: dependency('threads'),
  build_by_default: true)
