# OpenSubdiv oracle (C++, suite 'opensubdiv'): plain Catmull-Clark against
# Far's exact limit (PrimvarRefiner::Limit at uniformly refined vertices).
if have_osd
  test_osd_limit = executable('test_osd_limit', 'test_osd_limit.cpp',
    cpp_args: test_c_args,
    include_directories: test_inc,
    link_with: obj_reader_lib,
    dependencies: test_dep + [osd_dep])
  test('test_osd_limit', test_osd_limit, suite: 'opensubdiv', timeout: 300)
endif

# Open meshes (issue 3). test_osd_bf_boundary: the boundary oracle
# (tests/oracle/bf_boundary.c) against OpenSubdiv, no library call.
if have_osd
  test('test_osd_bf_boundary',
    executable('test_osd_bf_boundary', 'test_osd_bf_boundary.cpp',
      cpp_args: test_c_args,
      include_directories: test_inc + [include_directories('../oracle')],
      link_with: oracle_lib,
      dependencies: [libm, osd_dep]),
    suite: 'opensubdiv', timeout: 120)
endif
# test_osd_boundary: the library on open meshes against OpenSubdiv (the
# oracle library only reads the OBJ files and their tags).
if have_osd
  test('test_osd_boundary',
    executable('test_osd_boundary', 'test_osd_boundary.cpp',
      cpp_args: test_c_args,
      include_directories: test_inc + [include_directories('../oracle')],
      link_with: oracle_lib,
      dependencies: test_dep + [osd_dep]),
    suite: 'opensubdiv', timeout: 120)
endif
