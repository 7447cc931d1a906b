# Core: dependency-free C99. The table generator is built from the same
# sources (minus the static tables it produces) and run at build time.

conf = configuration_data()
conf.set('CCS_MAX_STATIC_VALENCE', max_valence)
config_h = configure_file(output: 'ccs_config.h', configuration: conf)

core_sources = files(
  'status.c',
  'format.c',
  'scheme.c',
  'rules.c',
  'tuned.c',
  'sector_net.c',
  'linalg.c',
  'eigen.c',
  'table_compute.c',
  'patch_kernels.c',
  'patch_eval.c',
  'curvature.c',
  'mesh_topology.c',
  'mesh_refine.c',
  'surface_build.c',
  'surface_eval.c',
  'surface_grid.c',
  'surface_curvature.c',
)

core_inc = [inc, include_directories('.')]

# Objects shared by the generator and the library; the generator pulls only
# what it references (no static-table lookup).
ccs_math = static_library('ccs_math', core_sources, config_h,
  include_directories: core_inc,
  dependencies: libm,
  pic: true,
  gnu_symbol_visibility: 'hidden',
  install: false)

gen_tables = executable('ccs_gen_tables', 'gen_tables.c',
  include_directories: core_inc,
  link_with: ccs_math,
  dependencies: libm,
  native: false)

static_tables_c = custom_target('static_tables',
  output: ['ccs_static_tables.c', 'ccs_static_tables.txt'],
  command: [gen_tables, '@OUTPUT0@', '@OUTPUT1@', max_valence.to_string()])

libccsmooth = both_libraries('ccsmooth',
  'static_lookup.c', static_tables_c[0], config_h,
  include_directories: core_inc,
  link_whole: ccs_math,
  dependencies: libm,
  gnu_symbol_visibility: 'hidden',
  version: meson.project_version(),
  install: true)

install_headers('../include/ccsmooth.h')

ccsmooth_dep = declare_dependency(
  link_with: libccsmooth.get_static_lib(),
  include_directories: inc,
  dependencies: libm)
meson.override_dependency('ccsmooth', ccsmooth_dep)

pkg = import('pkgconfig')
pkg.generate(libccsmooth,
  name: 'ccsmooth',
  description: 'Catmull-Clark subdivision surfaces with smoother extraordinary points',
  libraries: libm)
