# Test suites: unit, oracle, opensubdiv, cli, opencl. Benchmarks are built,
# not run by `meson test`.
# The meshes the suite reads (tests/data/meshes, OpenSubdiv's regression shapes).
data_dir = meson.project_source_root() / 'tests' / 'data'
test_c_args = ['-DCCS_DATA_DIR="' + data_dir + '"',
               '-DCCS_SOURCE_DIR="' + meson.project_source_root() + '"']
test_inc = [inc, include_directories('common'), include_directories('../lib'),
            include_directories('../cli')]
test_dep = [ccsmooth_dep, libm]

subdir('unit')
subdir('tuned')
subdir('oracle')
subdir('osd')
subdir('cli')
subdir('bench')
subdir('hardening')
subdir('opencl')
