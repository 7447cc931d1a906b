project('ccsmooth', 'c',
  version: '0.1.0',
  license: 'MIT',
  meson_version: '>=1.1',
  default_options: ['c_std=c99', 'warning_level=3', 'buildtype=release'])

cc = meson.get_compiler('c')
libm = cc.find_library('m', required: false)
add_project_arguments(cc.get_supported_arguments(
  '-Wshadow', '-Wstrict-prototypes', '-Wmissing-prototypes',
  '-Wno-unused-parameter',
  # sqrt never needs to set errno here (its arguments are >= 0): without
  # this flag GCC keeps a scalar call path and cannot vectorise it.
  '-fno-math-errno'), language: 'c')

max_valence = get_option('max_valence')
inc = include_directories('include')
is_cross = meson.is_cross_build()

subdir('lib')

cli_opt = get_option('cli')
have_cpp = add_languages('cpp', required: cli_opt.enabled() or get_option('opensubdiv').enabled(), native: false)
if have_cpp
  cxx = meson.get_compiler('cpp')
endif

# OpenSubdiv: the peer we measure against and the oracle for delta = 1.
have_osd = false
osd_dep = dependency('', required: false)
if have_cpp and not get_option('opensubdiv').disabled()
  osd_lib = cxx.find_library('osdCPU', required: get_option('opensubdiv'))
  if osd_lib.found() and cxx.has_header('opensubdiv/far/topologyRefiner.h')
    have_osd = true
    osd_dep = osd_lib
  endif
endif

# The OpenCL library first: the CLI's eval can use it.
subdir('opencl')
subdir('cli')
# The CMake package (after opencl: it describes libccsmooth_cl too).
subdir('cmake')
# The suite checks double results to 1e-12 and more: a real=float build
# is checked by embedded/ instead.
build_tests = get_option('tests') and get_option('real') == 'double'
if get_option('tests') and not build_tests
  warning('tests: the test suite needs real=double; only embedded/ checks are built')
endif
if build_tests
  subdir('tests')
  # The frame-loop example, built and run as a test (suite unit).
  subdir('examples')
endif
subdir('embedded')

summary({
  'max_valence': max_valence,
  'real': get_option('real'),
  'static_rules': get_option('static_rules').length() > 0 ? get_option('static_rules') : ['none'],
  'cli': build_cli,
  'opencl': build_opencl,
  'opensubdiv oracle': have_osd,
  'tests': build_tests,
}, section: 'ccsmooth')
