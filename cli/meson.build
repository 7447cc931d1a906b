# OBJ reader (C99, used by the CLI and the tests) and the ccsmooth tool.
obj_reader_lib = static_library('ccs_obj_reader', 'obj_reader.c',
  include_directories: inc)

# The tool is C++17 around the C99 core. It writes glTF itself (streamed,
# every write checked); tinygltf is only used by the tests that read its
# output back. meshoptimizer (Debian: libmeshoptimizer-dev, which ships a
# CMake config and no pkg-config file) is optional: without it the output
# is not reordered and --compress is refused.
build_cli = false
if have_cpp and not cli_opt.disabled()
  build_cli = true
  cli_cpp_args = cxx.get_supported_arguments('-Wshadow', '-Wno-unused-parameter')
  cli_thread_dep = dependency('threads')
  # `eval --backend cl` when the OpenCL batch evaluator is built.
  cli_cl_deps = []
  if build_opencl
    cli_cpp_args += ['-DCCS_HAVE_OPENCL=1']
    cli_cl_deps = [ccsmooth_cl_dep]
  endif
  meshopt_dep = dependency('meshoptimizer', modules: ['meshoptimizer::meshoptimizer'], required: false)
  if not meshopt_dep.found()
    meshopt_dep = cxx.find_library('meshoptimizer', has_headers: ['meshoptimizer.h'], required: false)
  endif
  cli_meshopt_deps = []
  if meshopt_dep.found()
    cli_cpp_args += ['-DCCS_HAVE_MESHOPTIMIZER=1']
    cli_meshopt_deps = [meshopt_dep]
  endif

  # Everything but main(), also linked by tests/cli and the benchmark.
  cli_core_lib = static_library('ccs_cli_core',
    'args.cpp',
    'atomic_file.cpp',
    'cmd_curvature.cpp',
    'cmd_eval.cpp',
    'cmd_info.cpp',
    'cmd_tessellate.cpp',
    'crease_sides.cpp',
    'curvature.cpp',
    'face_triangulation.cpp',
    'file_paths.cpp',
    'gltf_materials.cpp',
    'gltf_quantize.cpp',
    'gltf_writer.cpp',
    'huge_pages.cpp',
    'mesh_boundary.cpp',
    'mesh_optimize.cpp',
    'mesh_parts.cpp',
    'mtl_reader.cpp',
    'obj_materials.cpp',
    'obj_tags.cpp',
    'progress.cpp',
    'ptex_topology.cpp',
    'ray_curvature.cpp',
    'surface_loader.cpp',
    'surface_sampler.cpp',
    'tess_rates.cpp',
    'tessellator.cpp',
    'uv_surface.cpp',
    include_directories: inc,
    cpp_args: cli_cpp_args,
    link_with: obj_reader_lib,
    dependencies: [ccsmooth_dep, cli_thread_dep] + cli_cl_deps + cli_meshopt_deps,
    override_options: ['cpp_std=c++17'])
  cli_core_dep = declare_dependency(
    link_with: [cli_core_lib, obj_reader_lib],
    include_directories: [inc, include_directories('.')],
    dependencies: [ccsmooth_dep, cli_thread_dep] + cli_cl_deps + cli_meshopt_deps)

  ccsmooth_exe = executable('ccsmooth', 'main.cpp',
    cpp_args: cli_cpp_args,
    dependencies: cli_core_dep,
    override_options: ['cpp_std=c++17'],
    install: true)
endif
