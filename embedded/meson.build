# The embedded checks (issue 6, docs/embedding.md): the patch-level test
# against host double references, hosted or bare-metal under
# qemu-system-arm; in bare-metal builds also the size probes and the
# symbol check of the core library; on hosts the message formatter test.
if get_option('embedded_tests').disabled()
  subdir_done()
endif

bare_metal = host_machine.system() == 'none'
emb_inc = [inc, include_directories('../lib'), include_directories('../tests/common')]

# The symbol check: the core references no allocator, printf family or
# file functions (tools/check-core-symbols.sh).
nm_prog = find_program('nm', required: false)
check_symbols = find_program('../tools/check-core-symbols.sh')
if nm_prog.found()
  test('core_symbols', check_symbols,
    args: ['--nm', nm_prog.full_path(), libccsmooth_static],
    suite: 'embedded', timeout: 30)
endif

if not bare_metal
  test('format', executable('test_format', 'test_format.c',
      c_args: ['-DCCS_SOURCE_DIR="' + meson.project_source_root() + '"'],
      include_directories: emb_inc,
      link_with: libccsmooth_static,
      dependencies: libm),
    suite: 'embedded', timeout: 60)
endif

if bare_metal
  # Own start-up code and memory map (no newlib start-up, heap or stdio);
  # newlib supplies memcpy/memset and the float libm.
  ld_script = files('mps2.ld')
  emb_link_args = ['-nostartfiles', '-Wl,-T,' + meson.current_source_dir() / 'mps2.ld',
                   '-Wl,--gc-sections', '--specs=nano.specs']
  platform_src = 'target_mps2.c'
else
  ld_script = []
  emb_link_args = []
  platform_src = 'target_hosted.c'
endif

if bare_metal
  # Size probes: the patch level linked into a minimal firmware, and the
  # same firmware without the call.
  probe_args = get_option('real') == 'float' ? ['-DPROBE_FLOAT'] : []
  foreach p : [['size_probe', probe_args], ['size_base', probe_args + ['-DPROBE_BASE']]]
    exe = executable(p[0], 'size_probe.c', 'target_mps2.c',
      c_args: p[1],
      include_directories: emb_inc,
      link_with: libccsmooth_static,
      dependencies: libm,
      link_args: emb_link_args + ['-Wl,-Map,' + meson.current_build_dir() / p[0] + '.map'],
      link_depends: ld_script)
    if p[0] == 'size_probe' and nm_prog.found()
      test('probe_symbols', check_symbols,
        args: ['--nm', nm_prog.full_path()] + (get_option('real') == 'float' ? ['--no-double'] : []) + [exe],
        suite: 'embedded', timeout: 30)
    endif
  endforeach
endif

# The on-target test needs valences 3, 4, 5, 8 under every rule.
if max_valence < 8 or get_option('static_rules').length() < 3
  message('embedded: test_target needs max_valence >= 8 and every rule in static_rules; not built')
  subdir_done()
endif

# Reference values: computed on the build machine, in double.
gen_expected = executable('ccs_gen_expected', 'gen_expected.c',
  include_directories: inc,
  link_with: libccsmooth_native,
  dependencies: libm_native,
  native: is_cross)
expected_h = custom_target('expected_h',
  output: 'expected.h',
  command: [gen_expected, '@OUTPUT@'])

test_target = executable('test_target', 'test_target.c', platform_src, expected_h,
  include_directories: emb_inc,
  link_with: libccsmooth_static,
  dependencies: libm,
  link_args: emb_link_args + (bare_metal ? ['-Wl,-Map,' + meson.current_build_dir() / 'test_target.map'] : []),
  link_depends: ld_script)

if bare_metal
  # Board from the cross file ([properties] qemu_machine).
  qemu = find_program('qemu-system-arm', required: false, native: true)
  machine = meson.get_external_property('qemu_machine', 'mps2-an386')
  if qemu.found()
    test('target_qemu', qemu,
      args: ['-M', machine, '-nographic', '-monitor', 'none',
             '-semihosting-config', 'enable=on,target=native', '-kernel', test_target],
      suite: 'embedded', timeout: 300)
  endif
else
  test('target', test_target, suite: 'embedded', timeout: 120)
endif
