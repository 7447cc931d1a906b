# Suite 'cli': the ccsmooth tool end to end, and the OBJ reader.
# The glTF validator tests and cli_gltf_transform need node and
# `npm ci --prefix tests/cli` (package.json/package-lock.json here pin
# gltf-validator, @gltf-transform/core, @gltf-transform/extensions and
# meshoptimizer); without them they exit 77 (skipped) and say why.

test_obj_reader = executable('test_obj_reader', 'test_obj_reader.c',
  c_args: test_c_args,
  include_directories: test_inc,
  link_with: obj_reader_lib)
test('obj_reader', test_obj_reader, suite: 'cli', timeout: 60)

if build_cli
  cli_test_inc = test_inc + [include_directories('.')]

  # tinygltf reads the output back (an independent reader). Debian ships it
  # with pkg-config; only its header is used, the implementation is compiled
  # into gltf_load.cpp without image support.
  tinygltf_dep = dependency('tinygltf', required: false)
  have_tinygltf = tinygltf_dep.found() and cxx.has_header('tiny_gltf.h') \
    and cxx.has_header('nlohmann/json.hpp')
  if have_tinygltf
    gltf_load_lib = static_library('ccs_gltf_load', 'gltf_load.cpp',
      dependencies: tinygltf_dep.partial_dependency(compile_args: true, includes: true),
      override_options: ['cpp_std=c++17', 'warning_level=0'])

    test_cli_tessellate = executable('test_cli_tessellate', 'test_cli_tessellate.cpp',
      cpp_args: test_c_args,
      include_directories: cli_test_inc,
      link_with: gltf_load_lib,
      dependencies: [cli_core_dep] + test_dep,
      override_options: ['cpp_std=c++17'])
    test('cli_tessellate', test_cli_tessellate, args: [ccsmooth_exe],
      suite: 'cli', timeout: 600, is_parallel: false)

    test_cli_curvature = executable('test_cli_curvature', 'test_cli_curvature.cpp',
      cpp_args: test_c_args,
      include_directories: cli_test_inc,
      link_with: gltf_load_lib,
      dependencies: [cli_core_dep] + test_dep,
      override_options: ['cpp_std=c++17'])
    test('cli_curvature', test_cli_curvature, args: [ccsmooth_exe],
      suite: 'cli', timeout: 300)

    # t crease through the tool: tag semantics, info, errors, the
    # tessellated crease on the B-spline of its polygon, and semi-sharp
    # creases and vertices; the second run also validates the semi-sharp
    # outputs (77, skipped, without node or gltf-validator).
    test_cli_creases = executable('test_cli_creases', 'test_cli_creases.cpp',
      cpp_args: test_c_args,
      include_directories: cli_test_inc,
      link_with: gltf_load_lib,
      dependencies: [cli_core_dep] + test_dep,
      override_options: ['cpp_std=c++17'])
    test('cli_creases', test_cli_creases, args: [ccsmooth_exe], suite: 'cli', timeout: 300)
    test('cli_creases_validator', test_cli_creases, args: [ccsmooth_exe, files('validate_gltf.js')],
      suite: 'cli', timeout: 600, is_parallel: false)

    # Adaptive tessellation: error against the exact surface and size
    # against uniform levels (mesh_distance.h, tess_error.h); the benchmark
    # is built, not a test: build/tests/cli/bench_adaptive.
    test_cli_adaptive = executable('test_cli_adaptive', 'test_cli_adaptive.cpp',
      cpp_args: test_c_args,
      include_directories: cli_test_inc,
      link_with: gltf_load_lib,
      dependencies: [cli_core_dep] + test_dep,
      override_options: ['cpp_std=c++17'])
    test('cli_adaptive', test_cli_adaptive, args: [ccsmooth_exe], suite: 'cli', timeout: 240)
    bench_adaptive = executable('bench_adaptive', 'bench_adaptive.cpp',
      cpp_args: test_c_args,
      include_directories: cli_test_inc,
      link_with: gltf_load_lib,
      dependencies: [cli_core_dep] + test_dep,
      override_options: ['cpp_std=c++17'])
  else
    warning('tinygltf (libtinygltf-dev, nlohmann-json3-dev) not found: cli_tessellate and cli_curvature tests not built')
  endif

  test_cli_errors = executable('test_cli_errors', 'test_cli_errors.cpp',
    cpp_args: test_c_args,
    include_directories: cli_test_inc,
    dependencies: [cli_core_dep] + test_dep,
    override_options: ['cpp_std=c++17'])
  test('cli_errors', test_cli_errors, args: [ccsmooth_exe], suite: 'cli', timeout: 120)

  test_cli_eval = executable('test_cli_eval', 'test_cli_eval.cpp',
    cpp_args: test_c_args,
    include_directories: cli_test_inc,
    dependencies: [cli_core_dep] + test_dep,
    override_options: ['cpp_std=c++17'])
  test('cli_eval', test_cli_eval, args: [ccsmooth_exe], suite: 'cli', timeout: 120)

  # --uv-interpolation's options, faces without vt, a UV mesh the library
  # rejects (values against OpenSubdiv: tests/osd/test_osd_fvar).
  test_cli_fvar = executable('test_cli_fvar', 'test_cli_fvar.cpp',
    cpp_args: test_c_args,
    include_directories: cli_test_inc,
    dependencies: [cli_core_dep] + test_dep,
    override_options: ['cpp_std=c++17'])
  test('cli_fvar', test_cli_fvar, args: [ccsmooth_exe], suite: 'cli', timeout: 120)

  test_cli_tags = executable('test_cli_tags', 'test_cli_tags.cpp',
    cpp_args: test_c_args,
    include_directories: cli_test_inc,
    dependencies: [cli_core_dep] + test_dep,
    override_options: ['cpp_std=c++17'])
  test('cli_tags', test_cli_tags, args: [ccsmooth_exe], suite: 'cli', timeout: 120)

  test_cli_ray_curvature = executable('test_cli_ray_curvature', 'test_cli_ray_curvature.cpp',
    cpp_args: test_c_args,
    include_directories: cli_test_inc,
    dependencies: [cli_core_dep] + test_dep,
    override_options: ['cpp_std=c++17'])
  test('cli_ray_curvature', test_cli_ray_curvature, args: [ccsmooth_exe], suite: 'cli', timeout: 300)

  test_cli_validator = executable('test_cli_validator', 'test_cli_validator.cpp',
    cpp_args: test_c_args,
    include_directories: cli_test_inc,
    dependencies: test_dep,
    override_options: ['cpp_std=c++17'])
  test('cli_gltf_validator', test_cli_validator,
    args: [ccsmooth_exe, files('validate_gltf.js')],
    suite: 'cli', timeout: 600, is_parallel: false)

  # Materials and groups; the same program with validate_gltf.js also runs
  # the validator on every output it made. nlohmann-json3-dev reads them.
  if cxx.has_header('nlohmann/json.hpp')
    test_cli_materials = executable('test_cli_materials', 'test_cli_materials.cpp',
      cpp_args: test_c_args,
      include_directories: cli_test_inc,
      dependencies: test_dep,
      override_options: ['cpp_std=c++17'])
    test('cli_materials', test_cli_materials, args: [ccsmooth_exe], suite: 'cli', timeout: 300)
    test('cli_materials_validator', test_cli_materials,
      args: [ccsmooth_exe, files('validate_gltf.js')],
      suite: 'cli', timeout: 600, is_parallel: false)

    # Optimised, quantised and compressed output (decoded through
    # meshoptimizer when the tool has it); the second run also validates.
    test_cli_compact = executable('test_cli_compact', 'test_cli_compact.cpp',
      cpp_args: test_c_args + (meshopt_dep.found() ? ['-DCCS_HAVE_MESHOPTIMIZER=1'] : []),
      include_directories: cli_test_inc,
      dependencies: test_dep + cli_meshopt_deps,
      override_options: ['cpp_std=c++17'])
    test('cli_compact', test_cli_compact, args: [ccsmooth_exe], suite: 'cli', timeout: 600, is_parallel: false)
    test('cli_compact_validator', test_cli_compact,
      args: [ccsmooth_exe, files('validate_gltf.js')],
      suite: 'cli', timeout: 600, is_parallel: false)

    # A second glTF consumer: glTF Transform (npm @gltf-transform/core,
    # @gltf-transform/extensions, meshoptimizer; `npm ci --prefix tests/cli`)
    # loads the default, quantised and compressed outputs through
    # read_gltf_transform.mjs; counts, bounds and materials are checked
    # against the --no-optimize output. 77 (skipped) without node or them.
    test_cli_gltf_transform = executable('test_cli_gltf_transform', 'test_cli_gltf_transform.cpp',
      cpp_args: test_c_args,
      include_directories: cli_test_inc,
      dependencies: test_dep,
      override_options: ['cpp_std=c++17'])
    test('cli_gltf_transform', test_cli_gltf_transform,
      args: [ccsmooth_exe, files('read_gltf_transform.mjs')],
      suite: 'cli', timeout: 600, is_parallel: false)

    # A third consumer: Blender (Debian: `apt-get install blender
    # python3-numpy`; not installed by tools/setup-debian.sh) imports the
    # default and --quantize outputs of the materials fixture and cage.obj
    # headless through blender_import.py, in one run; objects, counts,
    # materials and bounds are checked against the files. 77 (skipped)
    # without blender on PATH ($BLENDER overrides). CI: tools/ci-clients.sh.
    test_cli_blender = executable('test_cli_blender', 'test_cli_blender.cpp',
      cpp_args: test_c_args,
      include_directories: cli_test_inc,
      dependencies: test_dep,
      override_options: ['cpp_std=c++17'])
    test('cli_blender', test_cli_blender,
      args: [ccsmooth_exe, files('blender_import.py')],
      suite: 'cli', timeout: 600, is_parallel: false)
  else
    warning('nlohmann/json.hpp (nlohmann-json3-dev) not found: cli_materials, cli_compact, cli_gltf_transform and cli_blender tests not built')
  endif

  # Benchmark (built, not a test): build/tests/cli/bench_tessellate
  bench_tessellate = executable('bench_tessellate', 'bench_tessellate.cpp',
    cpp_args: test_c_args,
    include_directories: cli_test_inc,
    dependencies: [cli_core_dep] + test_dep,
    override_options: ['cpp_std=c++17'])
endif
