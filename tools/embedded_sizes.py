#!/usr/bin/env python3
"""Size table of ccsmooth build directories (docs/embedding.md).

For each build directory: its configuration (real, static_rules,
max_valence, optimisation, from lib/ccs_config.h and `meson introspect`),
the core library's code (.text of every object of libccsmooth.a but the
static tables: the whole core, mesh level included), the static tables'
bytes (the allocated sections of ccs_static_tables.c.o: data arrays and
their directory), and for bare-metal builds what the patch level adds to a
firmware linked with --gc-sections (embedded/size_probe minus
embedded/size_base: code and read-only data).

Usage: embedded_sizes.py [--size SIZE] LABEL=BUILD_DIR...
(SIZE defaults to the `size` of the build's cross file, else `size`.)
"""
import json
import os
import re
import subprocess
import sys

# The Meson of tools/setup-debian.sh ($MESON, else this Python's mesonbuild),
# never a bare `meson` (it may be missing or Debian's older one).
MESON = os.environ.get('MESON', '').split() or [sys.executable, '-m', 'mesonbuild.mesonmain']

RULES = ['cc', 'paper', 'tuned']


def sections(size_prog, path):
    """{member: {section: bytes}} from `size -A` (an archive or one file)."""
    out = subprocess.run([size_prog, '-A', path], check=True, capture_output=True, text=True).stdout
    result, member = {}, None
    for line in out.splitlines():
        m = re.match(r'^(\S+)\s+(?:\(ex [^)]*\))?\s*:\s*$', line)
        if m:
            member = m.group(1)
            result[member] = {}
            continue
        m = re.match(r'^(\.\S+)\s+(\d+)\s+\d+', line)
        if m and member is not None:
            result[member][m.group(1)] = result[member].get(m.group(1), 0) + int(m.group(2))
    return result


def code(secs):
    return sum(v for k, v in secs.items() if k.startswith('.text'))


def ro(secs):
    return sum(v for k, v in secs.items() if k.startswith(('.rodata', '.data.rel.ro')))


def table_bytes(secs):
    return sum(v for k, v in secs.items() if k.startswith(('.rodata', '.data')))


def config(build):
    text = open(os.path.join(build, 'lib', 'ccs_config.h')).read()
    val = {m.group(1): int(m.group(2)) for m in re.finditer(r'#define (\w+) (\d+)', text)}
    rules = [r for i, r in enumerate(RULES) if val['CCS_STATIC_RULE_MASK'] >> i & 1]
    opts = json.loads(subprocess.run(MESON + ['introspect', '--buildoptions', build], check=True,
                                     capture_output=True, text=True).stdout)
    opt = {o['name']: o['value'] for o in opts}
    cross = opt.get('cross_file') or []
    return {
        'real': 'float' if val['CCS_REAL_FLOAT'] else 'double',
        'rules': ','.join(rules) or 'none',
        'maxv': val['CCS_MAX_STATIC_VALENCE'],
        'opt': '-O' + str(opt.get('optimization', '?')),
        'cross': os.path.basename(cross[0]) if cross else 'native',
    }


def size_program(build):
    """The cross file's `size`, else the host's."""
    try:
        info = json.loads(subprocess.run(MESON + ['introspect', '--machines', build], check=True,
                                         capture_output=True, text=True).stdout)
        if info['host']['system'] == 'none':
            return 'arm-none-eabi-size'
    except (subprocess.CalledProcessError, KeyError, ValueError):
        pass
    return 'size'


def main(argv):
    size_override = None
    if len(argv) > 2 and argv[1] == '--size':
        size_override, argv = argv[2], argv[2:]
    rows = []
    for arg in argv[1:]:
        label, _, build = arg.partition('=')
        if not build:
            label, build = os.path.basename(arg), arg
        size_prog = size_override or size_program(build)
        cfg = config(build)
        lib = os.path.join(build, 'lib', 'libccsmooth.a')
        members = sections(size_prog, lib)
        tab = [v for k, v in members.items() if 'ccs_static_tables' in k]
        core = sum(code(v) for k, v in members.items() if 'ccs_static_tables' not in k)
        tables = table_bytes(tab[0]) if tab else 0
        probe = os.path.join(build, 'embedded', 'size_probe')
        base = os.path.join(build, 'embedded', 'size_base')
        fw_code = fw_ro = '—'
        if os.path.exists(probe) and os.path.exists(base):
            p, b = list(sections(size_prog, probe).values())[0], list(sections(size_prog, base).values())[0]
            fw_code = '{:,}'.format(code(p) - code(b)).replace(',', ' ')
            fw_ro = '{:,}'.format(ro(p) - ro(b)).replace(',', ' ')
        rows.append((label, cfg, core, tables, fw_code, fw_ro))
    print('| configuration | real | static_rules | valences | opt | core library code | static tables '
          '| firmware: patch-level code | firmware: read-only data |')
    print('|---|---|---|---|---|---|---|---|---|')
    for label, cfg, core, tables, fw_code, fw_ro in rows:
        print('| {} | {} | {} | 3..{} | {} | {} | {} | {} | {} |'.format(
            label, cfg['real'], cfg['rules'], cfg['maxv'], cfg['opt'],
            '{:,}'.format(core).replace(',', ' '), '{:,}'.format(tables).replace(',', ' '), fw_code, fw_ro))
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
