# Unit tests (C99, suite 'unit'). Each is a small executable; most read the
# shared OpenSubdiv meshes through the OBJ reader.
threads_dep = dependency('threads')

unit_tests = {
  'test_bspline': {'timeout': 60},
  'test_derivatives': {'timeout': 120},
  'test_limit_point': {'timeout': 120},
  'test_continuity': {'timeout': 120},
  'test_affine': {'timeout': 60},
  'test_bad_input': {'timeout': 60},
  'test_size_query': {'timeout': 300},
  'test_grid': {'timeout': 120},
  'test_threads': {'timeout': 120, 'deps': [threads_dep]},
  'test_update': {'timeout': 300, 'deps': [threads_dep]},
  'test_sample_set': {'timeout': 300, 'deps': [threads_dep]},
  'test_bspline_simd': {'timeout': 60},
  'test_creases': {'timeout': 120},
  'test_semi_region': {'timeout': 300},
}

foreach name, opts : unit_tests
  exe = executable(name, name + '.c',
    c_args: test_c_args,
    include_directories: test_inc,
    link_with: obj_reader_lib,
    dependencies: test_dep + opts.get('deps', []))
  test(name, exe, suite: 'unit', timeout: opts.get('timeout'))
endforeach

# The include structure of lib/ and opencl/: no cycle; kernel headers
# layered, includes at their top, each compiling alone.
test('include_check', import('python').find_installation(),
  args: [files('include_check.py'), meson.project_source_root()] + cc.cmd_array(),
  suite: 'unit', timeout: 60)

# README.md's C example, exactly as users copy it: built and run.
readme_c = custom_target('readme_example_c',
  input: meson.project_source_root() / 'README.md',
  output: 'readme_example.c',
  command: [import('python').find_installation(), files('readme_code.py'), '@INPUT@', 'c', '@OUTPUT@'])
test('readme_example', executable('readme_example', readme_c,
    include_directories: test_inc, dependencies: test_dep),
  suite: 'unit', timeout: 30)

if have_cpp
  test_header_cpp = executable('test_header_cpp', 'test_header_cpp.cpp',
    cpp_args: ['-Wall', '-Wextra', '-pedantic'],
    include_directories: test_inc,
    dependencies: test_dep,
    override_options: ['cpp_std=c++11'])
  test('test_header_cpp', test_header_cpp, suite: 'unit', timeout: 30)
endif
