test('test_tuned', executable('test_tuned', 'test_tuned.c',
       c_args: test_c_args, include_directories: test_inc, dependencies: test_dep),
     suite: 'unit', timeout: 120)
test('test_surface_curvature', executable('test_surface_curvature', 'test_surface_curvature.c',
       c_args: test_c_args, include_directories: test_inc, dependencies: test_dep, link_with: obj_reader_lib),
     suite: 'unit', timeout: 60)
