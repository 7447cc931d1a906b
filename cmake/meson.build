# CMake package: <libdir>/cmake/ccsmooth/ccsmooth{Config,ConfigVersion}.cmake
# from plain templates (configure_file), so that the build does not need
# CMake itself.
fs = import('fs')

# Relocatable: the config finds the prefix from its own directory,
# <prefix>/<libdir>/cmake/ccsmooth. Meson gives libdir and includedir
# relative to the prefix when they are inside it; an absolute one (outside
# the prefix) is written as is and that part is not relocatable.
cmake_libdir = get_option('libdir')
cmake_incdir = get_option('includedir')
if fs.is_absolute(cmake_libdir)
  # The config's own place says nothing about the prefix then.
  cmake_prefix_expr = get_option('prefix')
  cmake_libdir_expr = cmake_libdir
else
  up = '${CMAKE_CURRENT_LIST_DIR}/../..'
  foreach part : cmake_libdir.split('/')
    if part not in ['', '.']
      up += '/..'
    endif
  endforeach
  cmake_prefix_expr = up
  cmake_libdir_expr = '${_ccsmooth_prefix}/' + cmake_libdir
endif
cmake_incdir_expr = fs.is_absolute(cmake_incdir) ? cmake_incdir : '${_ccsmooth_prefix}/' + cmake_incdir

# ccsmooth::ccsmooth is the shared library wherever one is installed; on
# bare-metal hosts (static only) and on Windows (DLL in bindir plus an
# import library, not handled here) it is the static one.
cmake_shared = host_machine.system() not in ['none', 'windows', 'cygwin']

cmake_conf = configuration_data()
cmake_conf.set('CCS_VERSION', meson.project_version())
cmake_conf.set('CCS_SIZEOF_VOID_P', cc.sizeof('void*'))
cmake_conf.set('CCS_PREFIX_EXPR', cmake_prefix_expr)
cmake_conf.set('CCS_LIBDIR_EXPR', cmake_libdir_expr)
cmake_conf.set('CCS_INCLUDEDIR_EXPR', cmake_incdir_expr)
cmake_conf.set('CCS_STATIC_NAME', fs.name(libccsmooth_static.full_path()))
cmake_conf.set('CCS_HAVE_SHARED', cmake_shared ? 'TRUE' : 'FALSE')
cmake_conf.set('CCS_SHARED_NAME', cmake_shared ? fs.name(libccsmooth.get_shared_lib().full_path()) : '')
cmake_conf.set('CCS_LIBM', libm.found() ? 'm' : '')
cmake_conf.set('CCS_HAVE_CL', build_opencl ? 'TRUE' : 'FALSE')
cmake_conf.set('CCS_CL_NAME', build_opencl ? fs.name(libccsmooth_cl.full_path()) : '')

cmake_install_dir = get_option('libdir') / 'cmake' / 'ccsmooth'
foreach f : ['ccsmoothConfig.cmake', 'ccsmoothConfigVersion.cmake']
  configure_file(input: f + '.in', output: f,
    configuration: cmake_conf,
    format: 'cmake@',
    install: true,
    install_dir: cmake_install_dir)
endforeach
