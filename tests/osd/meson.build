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
