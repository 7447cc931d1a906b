test('test_tuned', executable('test_tuned', 'test_tuned.c',
       c_args: test_c_args, include_directories: test_inc, dependencies: test_dep),
     suite: 'unit', timeout: 120)
