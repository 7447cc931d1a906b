# OpenCL batch evaluator against the CPU path (runs on PoCL's CPU device in
# CI; exits 77 = skipped only where no OpenCL platform/device exists).
if build_opencl
  test_cl_eval = executable('test_cl_eval', 'test_cl_eval.c',
    c_args: test_c_args,
    include_directories: test_inc,
    link_with: obj_reader_lib,
    dependencies: [ccsmooth_cl_dep, libm])
  test('cl_eval', test_cl_eval, suite: 'opencl', timeout: 900)
  test('cl_update', executable('test_cl_update', 'test_cl_update.c',
         c_args: test_c_args, include_directories: test_inc, link_with: obj_reader_lib,
         dependencies: [ccsmooth_cl_dep, libm]),
       suite: 'opencl', timeout: 900)
endif

if build_opencl and build_cli
  test('cli_backend', executable('test_cli_backend', 'test_cli_backend.c',
         c_args: test_c_args, include_directories: test_inc,
         dependencies: [ccsmooth_cl_dep, libm]),
       args: [ccsmooth_exe], suite: 'opencl', timeout: 300)
endif
