# Oracle tests: the library against an independent brute-force refiner
# (bruteforce.c, written from docs/scheme.md and, for the tuned rule, docs/tuned.md
# only; never from lib/). test_oracle_selfcheck checks
# the oracle itself and does not need the library.
oracle_lib = static_library('ccs_oracle', 'bruteforce.c', 'bf_boundary.c', 'bf_crease.c',
  c_args: test_c_args,
  include_directories: test_inc,
  dependencies: libm)

test('oracle_selfcheck',
  executable('test_oracle_selfcheck', 'test_oracle_selfcheck.c',
    c_args: test_c_args,
    include_directories: test_inc,
    link_with: oracle_lib,
    dependencies: libm),
  suite: 'oracle', timeout: 120)

foreach t : ['test_patch_oracle', 'test_mesh_oracle']
  test(t.substring(5),
    executable(t, t + '.c',
      c_args: test_c_args,
      include_directories: test_inc,
      link_with: oracle_lib,
      dependencies: test_dep),
    suite: 'oracle', timeout: 120)
endforeach

# Open meshes (issue 3): bf_boundary.c, the boundary-rule oracle, checks
# itself without the library (test_bf_boundary_selfcheck).
test('bf_boundary_selfcheck',
  executable('test_bf_boundary_selfcheck', 'test_bf_boundary_selfcheck.c',
    c_args: test_c_args,
    include_directories: test_inc,
    link_with: oracle_lib,
    dependencies: libm),
  suite: 'oracle', timeout: 120)

# Open meshes (issue 3): the library against bf_boundary.c.
test('boundary_oracle',
  executable('test_boundary_oracle', 'test_boundary_oracle.c',
    c_args: test_c_args,
    include_directories: test_inc,
    link_with: oracle_lib,
    dependencies: test_dep),
  suite: 'oracle', timeout: 120)

# Semi-sharp creases (issue 18): the library against bf_crease.c, the
# crease oracle (no OpenSubdiv needed).
test('crease_oracle',
  executable('test_crease_oracle', 'test_crease_oracle.c',
    c_args: test_c_args,
    include_directories: test_inc,
    link_with: oracle_lib,
    dependencies: test_dep),
  suite: 'oracle', timeout: 300)
