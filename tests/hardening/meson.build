# Suites 'hardening' and 'fuzz' (issue 4), and the valgrind test setup.
# tools/ci-hardening.sh runs them all: ASan+UBSan, valgrind, TSan and
# libFuzzer stages. See tests/fuzz/README.md.

# meson test -C build --setup valgrind: every test under memcheck; any
# error or leak fails the test. Slow tests are left out in CI by name
# (tools/ci-hardening.sh, VALGRIND_SKIP), not here, so a local run can
# still do everything.
add_test_setup('valgrind',
  exe_wrapper: ['valgrind', '--error-exitcode=1', '--leak-check=full',
                '--show-leak-kinds=definite,indirect,possible',
                '--errors-for-leak-kinds=definite,indirect,possible',
                '--track-origins=yes', '--quiet'],
  env: ['CCS_UNDER_VALGRIND=1'],
  timeout_multiplier: 40)

hard_threads_dep = dependency('threads')

hardening_tests = {
  'test_bad_corpus': {'args': [meson.project_source_root() / 'tests' / 'data' / 'bad'], 'timeout': 120},
  'test_limits': {'timeout': 300},
  'test_hard_threads': {'timeout': 300, 'deps': [hard_threads_dep]},
}
foreach name, opts : hardening_tests
  test(name.substring(5),
    executable(name, name + '.c',
      c_args: test_c_args,
      include_directories: test_inc + [include_directories('../fuzz')],
      link_with: obj_reader_lib,
      dependencies: test_dep + opts.get('deps', [])),
    args: opts.get('args', []),
    suite: 'hardening', timeout: opts.get('timeout'))
endforeach

# Fuzz targets. Each is also linked with a small main (replay.c) that runs
# the seed corpus and the regression corpus once, in every build: suite
# 'fuzz'. With clang and -fsanitize=fuzzer available, the libFuzzer
# binaries fuzz_<target> are defined too (not built by default; the CI
# stage builds them in a clang ASan+UBSan build dir, see tests/fuzz/README.md).
fuzz_dir = meson.project_source_root() / 'tests' / 'fuzz'
fuzz_targets = ['fuzz_obj', 'fuzz_build', 'fuzz_eval', 'fuzz_patch', 'fuzz_update']
have_libfuzzer = cc.get_id() == 'clang' and cc.links('''
#include <stddef.h>
#include <stdint.h>
int LLVMFuzzerTestOneInput(const uint8_t *d, size_t n);
int LLVMFuzzerTestOneInput(const uint8_t *d, size_t n) { (void)d; (void)n; return 0; }
''', args: ['-fsanitize=fuzzer'], name: 'libFuzzer (-fsanitize=fuzzer)')
foreach t : fuzz_targets
  src = files('..' / 'fuzz' / t + '.c')
  replay = executable('replay_' + t, src, files('../fuzz/replay.c'),
    c_args: test_c_args,
    include_directories: test_inc,
    link_with: obj_reader_lib,
    dependencies: test_dep)
  test('replay_' + t, replay,
    args: [fuzz_dir / 'seeds' / t, fuzz_dir / 'regressions' / t],
    suite: 'fuzz', timeout: 300)
  if have_libfuzzer
    executable(t, src,
      c_args: test_c_args + ['-fsanitize=fuzzer'],
      link_args: ['-fsanitize=fuzzer'],
      include_directories: test_inc,
      link_with: obj_reader_lib,
      dependencies: test_dep,
      build_by_default: false)
  endif
endforeach
