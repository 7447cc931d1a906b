#!/usr/bin/env python3
"""Writes ev_cage.obj: a closed quad cage with extraordinary vertices of
valence 3, 5, 6, 7, 8 and 12, for curvature comparisons of the rules.

A coarse "drum" polyhedron, every vertex of valence 3: a 12-gon cap on
top, an 8-gon cap below, and between them a ring of 20 vertices, 12 of them
joined to the top cap and 8 to the bottom one. The faces of the two bands
between the caps and the ring have 4 + (number of ring vertices of the other
kind they contain) sides: 4 and 5 above, 4 to 7 below. Two plain
Catmull-Clark steps (positions included) make it an all-quad cage in which
every face of the drum became a vertex of that valence and the extraordinary
vertices are two edges apart (no two share a face). The drum is irregular
(uneven ring spacing, a tilt) so that no extraordinary vertex has a
rotationally symmetric neighbourhood. Result: 480 quads, closed and
outward-oriented; valences 3 (40 vertices), 5 (13), 6 (2), 7 (1), 8 (1),
12 (1).
Usage: python3 make_ev_cage.py > ev_cage.obj
"""
import math

# Ring pattern: after each D (joined to the bottom cap) come u_j U's
# (joined to the top cap); lower faces have 4 + u_j sides.
U_AFTER_D = [1, 1, 2, 1, 3, 1, 2, 1]


def drum():
    ring = []
    for u in U_AFTER_D:
        ring.append('D')
        ring += ['U'] * u
    n = len(ring)  # 20
    pos, faces = [], []
    # Ring vertices at z = 0, unevenly spaced; caps above and below.
    for i in range(n):
        a = 2 * math.pi * (i + 0.18 * math.sin(3 * i)) / n
        pos.append((math.cos(a), math.sin(a), 0.05 * math.sin(2 * a)))
    top, bottom = [], []
    for i, kind in enumerate(ring):
        x, y, z = pos[i]
        if kind == 'U':
            top.append(len(pos))
            pos.append((0.72 * x, 0.72 * y, 0.75))
        else:
            bottom.append(len(pos))
            pos.append((0.65 * x, 0.65 * y, -0.7))
    ring_top = [i for i, k in enumerate(ring) if k == 'U']
    ring_bottom = [i for i, k in enumerate(ring) if k == 'D']
    # Caps, counter-clockwise seen from outside.
    faces.append(top[:])                 # z up: ccw seen from above
    faces.append(bottom[::-1])           # seen from below
    # Upper band: between consecutive U's.
    for j in range(len(ring_top)):
        a, b = ring_top[j], ring_top[(j + 1) % len(ring_top)]
        chain = []
        i = a
        while True:
            chain.append(i)
            if i == b:
                break
            i = (i + 1) % n
        # ring chain a..b (ccw seen from outside the side), then up.
        faces.append(chain + [top[(j + 1) % len(top)], top[j]])
    # Lower band: between consecutive D's.
    for j in range(len(ring_bottom)):
        a, b = ring_bottom[j], ring_bottom[(j + 1) % len(ring_bottom)]
        chain = []
        i = a
        while True:
            chain.append(i)
            if i == b:
                break
            i = (i + 1) % n
        faces.append([bottom[j], bottom[(j + 1) % len(bottom)]] + chain[::-1])
    return pos, faces


def catmull_clark(pos, faces):
    edges = {}
    for fi, f in enumerate(faces):
        for k in range(len(f)):
            a, b = f[k], f[(k + 1) % len(f)]
            edges.setdefault((min(a, b), max(a, b)), []).append(fi)
    fp = [tuple(sum(pos[v][c] for v in f) / len(f) for c in range(3)) for f in faces]
    V = len(pos)
    eidx = {}
    new = [None] * V
    epos = []
    for e, fs in edges.items():
        assert len(fs) == 2, "open or non-manifold edge"
        a, b = e
        eidx[e] = V + len(epos)
        epos.append(tuple((pos[a][c] + pos[b][c] + fp[fs[0]][c] + fp[fs[1]][c]) / 4 for c in range(3)))
    vf = [[] for _ in range(V)]
    ve = [[] for _ in range(V)]
    for fi, f in enumerate(faces):
        for v in f:
            vf[v].append(fi)
    for (a, b) in edges:
        ve[a].append(b)
        ve[b].append(a)
    for v in range(V):
        n = len(ve[v])
        Q = [sum(fp[f][c] for f in vf[v]) / n for c in range(3)]
        R = [sum((pos[v][c] + pos[w][c]) / 2 for w in ve[v]) / n for c in range(3)]
        new[v] = tuple((Q[c] + 2 * R[c] + (n - 3) * pos[v][c]) / n for c in range(3))
    out = new + epos
    F0 = len(out)
    out += fp
    quads = []
    for fi, f in enumerate(faces):
        m = len(f)
        for k in range(m):
            p, c, nx = f[(k - 1) % m], f[k], f[(k + 1) % m]
            quads.append([c, eidx[(min(c, nx), max(c, nx))], F0 + fi, eidx[(min(p, c), max(p, c))]])
    return out, quads


def main():
    pos, faces = drum()
    for _ in range(2):
        pos, faces = catmull_clark(pos, faces)
    # A pebble: stretched, tilted a little.
    t = 0.21
    ct, st = math.cos(t), math.sin(t)
    out = []
    for x, y, z in pos:
        x, y, z = 1.25 * x, 1.0 * y, 1.1 * z
        out.append((x, ct * y - st * z, st * y + ct * z))
    val = {}
    for f in faces:
        for v in f:
            val[v] = val.get(v, 0) + 1
    hist = {}
    for v in val.values():
        hist[v] = hist.get(v, 0) + 1
    print("# ccsmooth example cage for curvature comparisons: extraordinary")
    print("# vertices of valence %s (written by make_ev_cage.py)." %
          ", ".join("%d (%d)" % (k, hist[k]) for k in sorted(hist) if k != 4))
    print("# %d vertices, %d quads, closed and outward-oriented." % (len(out), len(faces)))
    for p in out:
        print("v %.9f %.9f %.9f" % p)
    for f in faces:
        print("f " + " ".join(str(v + 1) for v in f))


if __name__ == "__main__":
    main()
