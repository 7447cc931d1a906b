#!/usr/bin/env python3
"""Writes cage.obj: a rounded-cube "pebble" control cage for ccsmooth.

A cube with 5x5 quads per face, its vertices pulled half way to a sphere,
then two diagonal collapses that create extraordinary vertices:
  * an interior quad of the +z face collapsed along a diagonal: one
    valence-6 vertex and two valence-3 vertices;
  * the quad at the cube corner (+x,+y,-z) collapsed along its diagonal from
    the corner: one valence-5 vertex and two more valence-3 vertices.
With the eight valence-3 cube corners (one absorbed by the collapse) that
gives valences 3, 5 and 6 on a 148-quad closed, outward-oriented cage.
Usage: python3 make_cage.py > cage.obj
"""
import math

N = 5  # quads per cube face side


def cube_grid():
    index, pos, faces = {}, [], []

    def vid(p):
        key = tuple(round(c, 9) for c in p)
        if key not in index:
            index[key] = len(pos)
            pos.append(p)
        return index[key]

    # For each face: normal axis, sign; (u, v) axes chosen so u x v = normal.
    for axis in range(3):
        for sign in (1, -1):
            a, b = (axis + 1) % 3, (axis + 2) % 3
            if sign < 0:
                a, b = b, a
            for j in range(N):
                for i in range(N):
                    quad = []
                    for (di, dj) in ((0, 0), (1, 0), (1, 1), (0, 1)):
                        p = [0.0, 0.0, 0.0]
                        p[axis] = float(sign)
                        p[a] = -1 + 2 * (i + di) / N
                        p[b] = -1 + 2 * (j + dj) / N
                        quad.append(vid(tuple(p)))
                    faces.append(quad)
    return pos, faces


def collapse(pos, faces, fi, k):
    """Merges corner k of face fi with the opposite corner; drops the face."""
    q = faces[fi]
    a, c = q[k], q[(k + 2) % 4]
    pos[a] = tuple((x + y) / 2 for x, y in zip(pos[a], pos[c]))
    del faces[fi]
    for f in faces:
        for m, v in enumerate(f):
            if v == c:
                f[m] = a
    # Drop vertex c and renumber.
    del pos[c]
    for f in faces:
        for m, v in enumerate(f):
            if v > c:
                f[m] = v - 1


def find_face(pos, faces, centre):
    best, bi = None, -1
    for fi, f in enumerate(faces):
        m = [sum(pos[v][d] for v in f) / 4 for d in range(3)]
        dist = sum((m[d] - centre[d]) ** 2 for d in range(3))
        if best is None or dist < best:
            best, bi = dist, fi
    return bi


def main():
    pos, faces = cube_grid()
    # +z face, the quad at (u,v) cell (1,2): interior, collapse corner 0.
    fi = find_face(pos, faces, (-0.25, 0.25, 1.0))
    collapse(pos, faces, fi, 0)
    # Corner quad at (+x,+y,-z), on the -z face; collapse from the corner.
    fi = find_face(pos, faces, (0.75, 0.75, -1.0))
    q = faces[fi]
    k = max(range(4), key=lambda m: pos[q[m]][0] + pos[q[m]][1] - pos[q[m]][2])
    collapse(pos, faces, fi, k)
    # Pull half way to a sphere and squash a little: a pebble.
    out = []
    for p in pos:
        r = math.sqrt(sum(c * c for c in p))
        s = [0.5 * c + 0.5 * c / r * 1.25 for c in p]
        out.append((1.2 * s[0], 1.0 * s[1], 0.8 * s[2]))
    print("# ccsmooth example cage: a rounded-cube pebble with extraordinary")
    print("# vertices of valence 3, 5 and 6 (written by make_cage.py).")
    print("# %d vertices, %d quads, closed and outward-oriented." % (len(out), len(faces)))
    for p in out:
        print("v %.6f %.6f %.6f" % p)
    for f in faces:
        print("f " + " ".join(str(v + 1) for v in f))


main()
