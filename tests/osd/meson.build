# OpenSubdiv oracle (C++, suite 'opensubdiv'): plain Catmull-Clark against
# Far's exact limit (PrimvarRefiner::Limit at uniformly refined vertices).
if have_osd
  test_osd_limit = executable('test_osd_limit', 'test_osd_limit.cpp',
    cpp_args: test_c_args,
    include_directories: test_inc,
    link_with: obj_reader_lib,
    dependencies: test_dep + [osd_dep])
  test('test_osd_limit', test_osd_limit, suite: 'opensubdiv', timeout: 300)
endif

# Open meshes (issue 3). test_osd_bf_boundary: the boundary oracle
# (tests/oracle/bf_boundary.c) against OpenSubdiv, no library call.
if have_osd
  test('test_osd_bf_boundary',
    executable('test_osd_bf_boundary', 'test_osd_bf_boundary.cpp',
      cpp_args: test_c_args,
      include_directories: test_inc + [include_directories('../oracle')],
      link_with: oracle_lib,
      dependencies: [libm, osd_dep]),
    suite: 'opensubdiv', timeout: 120)
endif
# test_osd_boundary: the library on open meshes against OpenSubdiv (the
# oracle library only reads the OBJ files and their tags).
if have_osd
  test('test_osd_boundary',
    executable('test_osd_boundary', 'test_osd_boundary.cpp',
      cpp_args: test_c_args,
      include_directories: test_inc + [include_directories('../oracle')],
      link_with: oracle_lib,
      dependencies: test_dep + [osd_dep]),
    suite: 'opensubdiv', timeout: 120)
endif
# test_osd_fvar: the CLI's face-varying UVs (cli/uv_surface.h,
# --uv-interpolation) against PrimvarRefiner::LimitFaceVarying on every
# catmark_fvar_* mesh and the other creased meshes with vt, with and
# without creases, every FVarLinearInterpolation mode, and the
# tessellator's TEXCOORD_0 (seams, `all` = bilinear).
if have_osd and build_cli
  test_osd_fvar_exe = executable('test_osd_fvar', 'test_osd_fvar.cpp',
      cpp_args: test_c_args,
      include_directories: test_inc,
      dependencies: test_dep + [osd_dep, cli_core_dep],
      override_options: ['cpp_std=c++17'])
  test('test_osd_fvar', test_osd_fvar_exe,
    suite: ['opensubdiv', 'cli'], timeout: 300)
  # test_osd_fvar_drops_creases: the UV surface built without the mesh's
  # creases (the oracle keeps them), which must fail.
  test('test_osd_fvar_drops_creases', test_osd_fvar_exe, args: ['--drop-uv-creases'],
    should_fail: true, suite: ['opensubdiv', 'cli'], timeout: 300)
endif

# Creases (issue 18). test_osd_bf_crease: the crease oracle
# (tests/oracle/bf_crease.c) against OpenSubdiv, no library call;
# test_osd_bf_crease_fails / _fails_blend: the same with a wrong Chaikin
# weight (--debug 1) / without the fractional blend (--debug 2), which
# must fail.
if have_osd
  test_osd_bf_crease = executable('test_osd_bf_crease', 'test_osd_bf_crease.cpp',
    cpp_args: test_c_args,
    include_directories: test_inc + [include_directories('../oracle')],
    link_with: oracle_lib,
    dependencies: [libm, osd_dep])
  test('test_osd_bf_crease', test_osd_bf_crease, suite: 'opensubdiv', timeout: 300)
  test('test_osd_bf_crease_fails', test_osd_bf_crease, args: ['--debug', '1', '--quick'],
    should_fail: true, suite: 'opensubdiv', timeout: 300)
  test('test_osd_bf_crease_fails_blend', test_osd_bf_crease, args: ['--debug', '2', '--quick'],
    should_fail: true, suite: 'opensubdiv', timeout: 300)
endif
# test_osd_creases: the library's infinitely sharp and semi-sharp creases
# and sharp vertices (both crease methods) against OpenSubdiv (darts against
# the limit of OpenSubdiv's own refinement; about a minute, 3 GB at its peak
# for catmark_single_crease at L = 8); test_osd_creases_fails: ccsmooth's
# mesh only changed (--debug-perturb: the first semi-sharp value raised, or
# the first crease dropped), which must fail.
if have_osd
  test_osd_creases = executable('test_osd_creases', 'test_osd_creases.cpp',
    cpp_args: test_c_args,
    include_directories: test_inc + [include_directories('../oracle')],
    link_with: oracle_lib,
    dependencies: test_dep + [osd_dep])
  test('test_osd_creases', test_osd_creases, suite: 'opensubdiv', timeout: 300)
  test('test_osd_creases_fails', test_osd_creases, args: ['--debug-perturb', '--quick'],
    should_fail: true, suite: 'opensubdiv', timeout: 120)
endif
