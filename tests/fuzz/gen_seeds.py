#!/usr/bin/env python3
"""Writes the seed corpora under tests/fuzz/seeds/<target>/ (committed; rerun
after changing an input format). OBJ seeds are the small meshes of
tests/data/meshes plus hand-made cases; fuzz_build seeds are the same meshes
in fuzz_build's binary format; fuzz_eval and fuzz_patch seeds cover each
mesh, scheme and valence class.

    python3 tests/fuzz/gen_seeds.py [path/to/meshes]
"""
import glob, os, struct, sys

here = os.path.dirname(os.path.abspath(__file__))
meshes = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, '..', 'data', 'meshes')
out = os.path.join(here, 'seeds')


def write(target, name, data):
    d = os.path.join(out, target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), 'wb') as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def parse_obj(text, tags=False):
    vs, fs, cr, co = [], [], [], []
    for line in text.splitlines():
        w = line.split()
        if not w:
            continue
        if w[0] == 'v':
            vs.append([float(x) for x in w[1:4]])
        elif w[0] == 'f':
            fs.append([int(x.split('/')[0]) - 1 for x in w[1:]])
        elif w[0] == 't' and len(w) > 2 and w[1] in ('crease', 'corner'):
            ni, nf = [int(x) for x in w[2].split('/')[:2]]
            ix, sh = [int(x) for x in w[3:3 + ni]], [float(x) for x in w[3 + ni:3 + ni + nf]]
            if w[1] == 'crease':
                cr += [(ix[2 * k], ix[2 * k + 1], sh[min(k, nf - 1)]) for k in range(ni // 2)]
            else:
                co += [(v, sh[min(k, nf - 1)]) for k, v in enumerate(ix)]
    return (vs, fs, cr, co) if tags else (vs, fs)


# fz_sharpness's selectors; anything else as raw bytes (selector 12).
SHARP = {10.0: 0, 12.0: 3, 0.0: 4, -1.0: 5, float('inf'): 7, 2.5: 8}


def enc_sharp(x):
    if x != x:
        return bytes([6])
    return bytes([SHARP[x]]) if x in SHARP else bytes([12]) + struct.pack('<d', x)


def enc_creases(cr, co=(), method=0):
    """fz_read_creases' trailing block; an end None picks the edge after
    face corner b (a's bit 15)."""
    b = bytearray([len(cr)])
    for a, c, x in cr:
        b += struct.pack('<HH', 0x8000 | c, 0) if a is None else struct.pack('<HH', a + 2, c + 2)
        b += enc_sharp(x)
    b += bytes([len(co)])
    for v, x in co:
        b += struct.pack('<H', v + 2) + enc_sharp(x)
    return bytes(b + bytes([method]))


def enc_build(vs, fs, scheme=0, mode=0, small=128):
    b = bytearray([scheme, mode, small])
    b += struct.pack('<HH', len(vs), len(fs))
    for f in fs:
        b += bytes([len(f)]) if len(f) < 255 else bytes([255]) + struct.pack('<H', len(f))
    for f in fs:
        for i in f:
            b += struct.pack('<H', i + 2)
    for v in vs:
        for c in v:
            if mode & 1:
                b += struct.pack('<d', c)
            else:
                b += struct.pack('<h', max(-32768, min(32767, int(round(c * 256)))))
    return bytes(b)


CUBE = """v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1
f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n"""

hand = {
    'cube.obj': CUBE,
    'cube_vt_vn.obj': CUBE.replace('f 1 4 3 2', 'f 1/1/1 4/2/1 3/3/1 2/4/1') + 'vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n',
    'cube_negative.obj': CUBE + 'f -1 -2 -3\n',
    'cube_tags.obj': CUBE + 't interpolateboundary 1/0/0 1\nt corner 1/1/0 3 5.0\nt hole 1/0/0 2\nt crease 2/1/0 1 2 4.0\n',
    'tetra.obj': 'v 1 1 1\nv -1 -1 1\nv -1 1 -1\nv 1 -1 -1\nf 1 2 3\nf 1 4 2\nf 1 3 4\nf 2 4 3\n',
    'index0.obj': 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n',
    'beyond.obj': 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n',
    'nan.obj': CUBE.replace('v 1 1 1', 'v nan 1 inf'),
    'crlf.obj': CUBE.replace('\n', '\r\n'),
    'continuation.obj': 'v 0 0 \\\n0\n' + CUBE,
    'empty.obj': '',
    'comment.obj': '# nothing\n',
    'big_index.obj': 'v 0 0 0\nf 1 2147483647 -2147483648\n',
}


# Crease cases (OBJ and binary): a dart ending a crease in a 4x4 grid, a
# crease loop on the cube, a crease corner (three creases at a vertex), a
# sharp vertex; and values the build must reject by name.
GRID = ''.join('v %d %d %g\n' % (i, j, 0.25 * ((i * j) % 3)) for j in range(5) for i in range(5)) + \
    ''.join('f %d %d %d %d\n' % (5 * j + i + 1, 5 * j + i + 2, 5 * j + i + 7, 5 * j + i + 6)
            for j in range(4) for i in range(4))
crease_cases = {
    'grid_dart': (GRID, [(6, 7, 10.0), (7, 8, 10.0)], []),
    'grid_dart_line': (GRID, [(11, 12, 12.0)], []),
    'grid_crossing': (GRID, [(2, 7, 10.0), (7, 12, 10.0), (12, 17, 10.0), (10, 11, 10.0), (11, 12, 10.0),
                             (12, 13, 10.0), (13, 14, 10.0)], []),
    'grid_corner': (GRID, [(6, 7, 10.0), (7, 8, 10.0)], [(7, 10.0)]),
    'cube_loop': (CUBE, [(4, 5, 10.0), (5, 6, 10.0), (6, 7, 10.0), (7, 4, 10.0)], []),
    'cube_crease_corner': (CUBE, [(0, 1, 10.0), (0, 3, 10.0), (0, 4, 10.0)], []),
    'cube_sharp_vertex': (CUBE, [(0, 1, 10.0)], [(6, 10.0), (2, 0.0)]),
    'bad_semi_sharp': (CUBE, [(0, 1, 10.0), (1, 2, 2.5)], []),
    'bad_vertex_semi_sharp': (CUBE, [], [(3, 0.5)]),
    'bad_no_edge': (CUBE, [(0, 6, 10.0)], []),
    'bad_repeat': (CUBE, [(0, 1, 10.0), (1, 0, 10.0)], []),
    'bad_negative': (CUBE, [(0, 1, -1.0)], []),
    'bad_same_vertex': (CUBE, [(2, 2, 10.0)], []),
    'bad_vertex_repeat': (CUBE, [], [(1, 10.0), (1, 12.0)]),
}


def inf(cr):
    """Every tagged edge infinitely sharp, once (a later OBJ tag replaces)."""
    return [(a, b, 10.0) for a, b in dict((frozenset(e[:2]), e[:2]) for e in cr).values()]


def obj_tags(cr, co):
    t = ''.join('t crease 2/1/0 %d %d %r\n' % c for c in cr)
    return t + ''.join('t corner 1/1/0 %d %r\n' % c for c in co)


def main():
    for name, (text, cr, co) in crease_cases.items():
        write('fuzz_obj', 'crease_' + name + '.obj', text + obj_tags(cr, co))
        vs, fs = parse_obj(text)
        write('fuzz_build', 'crease_' + name + '.bin', enc_build(vs, fs) + enc_creases(cr, co))
    write('fuzz_obj', 'crease_chaikin.obj', GRID + obj_tags([(6, 7, 10.0)], []) + 't creasemethod 0/0/1 chaikin\n')
    write('fuzz_obj', 'crease_bad_method.obj', CUBE + 't creasemethod 1/0/0 7\n')
    write('fuzz_obj', 'crease_bad_pairs.obj', CUBE + 't crease 3/1/0 1 2 3 10\n')
    write('fuzz_obj', 'crease_per_pair.obj', CUBE + 't crease 4/2/0 0 1 1 2 10 12\n')
    vs, fs = parse_obj(GRID)
    write('fuzz_build', 'crease_by_corner.bin', enc_build(vs, fs) + enc_creases([(None, 5, 10.0), (None, 6, 10.0), (None, 40, 12.0)]))
    write('fuzz_build', 'crease_nan.bin', enc_build(vs, fs) + enc_creases([(6, 7, float('nan'))]))
    # Ends beyond the mesh (err must name only ends that are vertices).
    write('fuzz_build', 'crease_end_beyond.bin', enc_build(vs, fs) + enc_creases([(5000, 1, 10.0), (-2, -2, 10.0)]))
    write('fuzz_build', 'crease_bad_method.bin', enc_build(vs, fs) + enc_creases([(6, 7, 10.0)], method=0x83))

    for name, text in hand.items():
        write('fuzz_obj', name, text)
    for path in sorted(glob.glob(os.path.join(meshes, '*.obj'))):
        if os.path.getsize(path) > 4096:
            continue
        text = open(path).read()
        base = os.path.basename(path)[:-4]
        write('fuzz_obj', base + '.obj', text)
        vs, fs = parse_obj(text)
        if len(vs) < 65536 and all(len(f) < 65536 for f in fs):
            write('fuzz_build', base + '.bin', enc_build(vs, fs, scheme=(len(vs) % 8) << 1, small=len(fs) * 17 % 256))
        # The file's creases and corners as tagged, and all made infinitely sharp.
        vs, fs, cr, co = parse_obj(text, tags=True)
        if (cr or co) and len(vs) < 65536 and len(cr) < 256 and len(co) < 256:
            write('fuzz_build', base + '_tags.bin', enc_build(vs, fs) + enc_creases(cr, co))
            write('fuzz_build', base + '_inf.bin', enc_build(vs, fs) + enc_creases(inf(cr), [(v, 10.0) for v, x in co]))
    vs, fs = parse_obj(CUBE)
    write('fuzz_build', 'cube_cc.bin', enc_build(vs, fs, 0))
    write('fuzz_build', 'cube_default_stride.bin', enc_build(vs, fs, 0, mode=6))
    write('fuzz_build', 'cube_raw.bin', enc_build(vs, fs, 2, mode=1))
    vs, fs = parse_obj(hand['tetra.obj'])
    write('fuzz_build', 'tetra_paper.bin', enc_build(vs, fs, 1 | (3 << 1)))

    # fuzz_update: fuzz_build's mesh, then frames [kind][vertex u16][dx dy dz]
    # (kind & 3: 0 translate, 1 move one vertex, 2 NaN, 3 Inf; & 4 float).
    def frames(*fr):
        out = bytes([len(fr) - 1])
        for kind, v, d in fr:
            out += bytes([kind]) + struct.pack('<H', v) + struct.pack('<hhh', *d)
        return out
    # Frame 0 is read as [vertex u16] only, so the frames end after 3 + 9 *
    # count bytes; cut there, so that nothing is read as creases.
    moves = frames((1, 0, (0, 0, 0)), (0, 3, (64, -32, 16)), (1, 2, (200, 0, -90)), (2, 1, (0, 0, 0)),
                   (5, 4, (10, 20, 30)), (3, 0, (0, 0, 0)), (4, 5, (-7, 7, 0)))
    moves = moves[:3 + 9 * moves[0]]
    for path in sorted(glob.glob(os.path.join(meshes, '*.obj'))):
        if os.path.getsize(path) > 2048:
            continue
        base = os.path.basename(path)[:-4]
        vs, fs = parse_obj(open(path).read())
        if len(vs) < 65536 and all(len(f) < 65536 for f in fs):
            write('fuzz_update', base + '.bin', bytes(enc_build(vs, fs, scheme=(len(vs) % 8) << 1, mode=(len(fs) & 1) << 3)) + moves)
    vs, fs = parse_obj(CUBE)
    write('fuzz_update', 'cube_stride.bin', bytes(enc_build(vs, fs, 2, mode=2)) + moves)
    # With creases (after the frames): the crease cases, and meshes' tags made infinite.
    for name, (text, cr, co) in crease_cases.items():
        vs, fs = parse_obj(text)
        write('fuzz_update', 'crease_' + name + '.bin', enc_build(vs, fs, mode=2 if 'cube' in name else 0) + moves +
              enc_creases(cr, co))
    for base in ('catmark_inf_crease0', 'catmark_cubes_infsharp', 'catmark_dart_edgecorner', 'catmark_fvar_project0'):
        vs, fs, cr, co = parse_obj(open(os.path.join(meshes, base + '.obj')).read(), tags=True)
        write('fuzz_update', base + '_inf.bin', enc_build(vs, fs) + moves + enc_creases(inf(cr), [(v, 10.0) for v, x in co]))

    # fuzz_eval: [mesh][scheme][mask][count] then samples [face sel][u][v]
    # (fz_param: 0 -> 0, 1 -> 1, 2 -> denormal, 4 -> 1e-300, 13 -> u32).
    def p_u32(x):
        return bytes([13]) + struct.pack('<I', int(x * 4294967295))
    for mesh in range(5):
        for scheme in (0, 1, 2, 7, 0x80):
            s = bytes([mesh, scheme & 0x7f, scheme & 0x80, 6])
            s += bytes([0, 0, 0]) + bytes([1, 0, 0]) + bytes([2, 4, 2])
            s += bytes([3]) + p_u32(0.3) + p_u32(0.7)
            s += bytes([4]) + p_u32(0.01) + bytes([6, 5])
            s += bytes([5, 1, 1])
            write('fuzz_eval', 'mesh%d_scheme%02x.bin' % (mesh, scheme), s)

    # fuzz_patch: [valence+2][scheme][flags][u][v] coordinates (int16/256).
    import math
    for n in (3, 4, 5, 6, 8, 16, 32, 33, 40, 128, 129, 2):
        k = 2 * n + 8 if 3 <= n <= 128 else 16
        for flags, uv in ((0, (13, 13)), (2, (0, 0)), (4, (4, 2))):
            b = bytearray([n + 2, 3 << 1, flags])
            for q in uv:
                b += bytes([q]) + (struct.pack('<I', 0x40000000) if q == 13 else b'')
            for i in range(k):
                a = 2 * math.pi * i / max(n, 3)
                for c in (math.cos(a) * (1 + i // max(n, 1)), math.sin(a) * (1 + i // max(n, 1)), 0.1 * (i % 3)):
                    b += struct.pack('<h', int(c * 256))
            write('fuzz_patch', 'n%d_f%d.bin' % (n, flags), bytes(b))


main()
