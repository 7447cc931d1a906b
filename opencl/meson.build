# OpenCL batch evaluator: libccsmooth_cl (include/ccsmooth_cl.h) over the
# ICD loader. The kernel text is lib/eval_kernels.h (the core's own
# evaluation code) plus ccs_eval.cl, embedded at build time by ccs_cl_embed
# with the core's configuration #defines prepended.
build_opencl = false
opencl_opt = get_option('opencl')
cl_dep = dependency('OpenCL', required: opencl_opt)
if not cl_dep.found()
  cl_dep = cc.find_library('OpenCL', required: opencl_opt)
endif
if cl_dep.found() and cc.has_header('CL/cl.h', dependencies: cl_dep, required: opencl_opt)
  build_opencl = true
  cl_embed = executable('ccs_cl_embed', 'cl_embed.c', config_h,
    include_directories: core_inc,
    link_with: ccs_math,
    dependencies: libm,
    native: false)
  cl_source_c = custom_target('ccs_cl_source',
    input: ['../lib/eval_kernels.h', 'ccs_eval.cl', 'ccs_set.cl', 'ccs_update.cl'],
    depend_files: files('../lib/fan_kernels.h', '../lib/kernel_base.h', '../lib/patch_layout.h',
                        'update_levels.h'),
    output: 'ccs_cl_source.c',
    command: [cl_embed, '@OUTPUT@', '@INPUT@'])
  libccsmooth_cl = static_library('ccsmooth_cl', 'cl_host.c', 'cl_update.c', 'cl_set.c', cl_source_c, config_h,
    include_directories: core_inc,
    link_with: libccsmooth.get_static_lib(),
    dependencies: [cl_dep, libm],
    install: true)
  install_headers('../include/ccsmooth_cl.h')
  ccsmooth_cl_dep = declare_dependency(
    link_with: [libccsmooth_cl, libccsmooth.get_static_lib()],
    include_directories: inc,
    dependencies: [cl_dep, libm])
  meson.override_dependency('ccsmooth_cl', ccsmooth_cl_dep)

  # libccsmooth_cl is static only, so -lOpenCL goes into the public Libs
  # (a plain `pkg-config --libs` link needs it too) and the core comes from
  # Requires: ccsmooth, after -lccsmooth_cl. Written out rather than
  # generated from the target, which would repeat -lm -lccsmooth from its
  # link_with. cl_host.c uses no hidden core symbol, so the shared
  # libccsmooth serves it as well as the static one (tools/ci-packaging.sh
  # links both ways).
  pkg.generate(
    name: 'ccsmooth_cl',
    description: 'OpenCL batch evaluation of ccsmooth surfaces',
    requires: 'ccsmooth',
    libraries: ['-L${libdir}', '-lccsmooth_cl', '-lOpenCL'])
endif
