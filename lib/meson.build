# Core: dependency-free C99. The table generator is built from the same
# sources (minus the static tables it produces) and run at build time, on
# the build machine: in a cross build from a native copy of them.

# Options real and static_rules (meson.options): the static tables' type
# and the rules baked in (bit r = ccs_rule r).
real = get_option('real')
rule_bits = {'cc': 1, 'paper': 2, 'tuned': 4}
rule_mask = 0
rule_rows = 0
baked = []
foreach r, bit : rule_bits
  if r in get_option('static_rules')
    rule_mask += bit
    rule_rows += 1
    baked += r
  endif
endforeach

conf = configuration_data()
conf.set('CCS_MAX_STATIC_VALENCE', max_valence)
conf.set('CCS_REAL_FLOAT', real == 'float' ? 1 : 0)
conf.set('CCS_STATIC_RULE_MASK', rule_mask)
conf.set('CCS_STATIC_ROWS', rule_rows)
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
  'arena.c',
  'mesh_topology.c',
  'mesh_creases.c',
  'mesh_refine.c',
  'mesh_region.c',
  'mesh_sharp.c',
  'patch_gather.c',
  'patch_fill.c',
  'surface_layout.c',
  'surface_build.c',
  'topology_build.c',
  'surface_update.c',
  'surface_eval.c',
  'surface_grid.c',
  'surface_curvature.c',
  'sample_set.c',
  'bspline_simd.c',
)
if real == 'float'
  # The patch level in float (static tables in float).
  core_sources += files('patch_evalf.c')
endif

core_inc = [inc, include_directories('.')]

# Objects shared by the generator and the library; the generator pulls only
# what it references (no static-table lookup).
ccs_math = static_library('ccs_math', core_sources, config_h,
  include_directories: core_inc,
  dependencies: libm,
  pic: host_machine.system() != 'none',
  gnu_symbol_visibility: 'hidden',
  install: false)

# The generator computes in double on the build machine whatever `real`
# is; in a cross build from a native copy of the math objects.
if is_cross
  add_languages('c', native: true, required: true)
  cc_native = meson.get_compiler('c', native: true)
  libm_native = cc_native.find_library('m', required: false)
  ccs_math_native = static_library('ccs_math_native', core_sources, config_h,
    include_directories: core_inc,
    dependencies: libm_native,
    native: true,
    install: false)
else
  libm_native = libm
  ccs_math_native = ccs_math
endif

gen_tables = executable('ccs_gen_tables', 'gen_tables.c',
  include_directories: core_inc,
  link_with: ccs_math_native,
  dependencies: libm_native,
  native: is_cross)

static_tables_c = custom_target('static_tables',
  output: ['ccs_static_tables.c', 'ccs_static_tables.txt'],
  command: [gen_tables, '@OUTPUT0@', '@OUTPUT1@', max_valence.to_string(),
            baked.length() > 0 ? ','.join(baked) : 'none', real])

# Bare-metal targets (cross file system 'none') get the static library
# only.
ccs_lib_kwargs = {
  'include_directories': core_inc,
  'link_whole': ccs_math,
  'dependencies': libm,
  'gnu_symbol_visibility': 'hidden',
  'pic': host_machine.system() != 'none',
  'install': true,
}
if host_machine.system() == 'none'
  libccsmooth = static_library('ccsmooth', 'static_lookup.c', static_tables_c[0], config_h,
    kwargs: ccs_lib_kwargs)
  libccsmooth_static = libccsmooth
else
  libccsmooth = both_libraries('ccsmooth', 'static_lookup.c', static_tables_c[0], config_h,
    version: meson.project_version(),
    kwargs: ccs_lib_kwargs)
  libccsmooth_static = libccsmooth.get_static_lib()
endif

# The whole library for the build machine (host-side reference programs of
# the embedded checks); the same library when not cross-compiling.
if is_cross
  libccsmooth_native = static_library('ccsmooth_native', 'static_lookup.c', static_tables_c[0], config_h,
    include_directories: core_inc,
    link_whole: ccs_math_native,
    dependencies: libm_native,
    native: true,
    build_by_default: false,
    install: false)
else
  libccsmooth_native = libccsmooth_static
endif

install_headers('../include/ccsmooth.h')

ccsmooth_dep = declare_dependency(
  link_with: libccsmooth_static,
  include_directories: inc,
  dependencies: libm)
meson.override_dependency('ccsmooth', ccsmooth_dep)

pkg = import('pkgconfig')
pkg.generate(libccsmooth,
  name: 'ccsmooth',
  description: 'Catmull-Clark subdivision surfaces with smoother extraordinary points',
  libraries: libm)
