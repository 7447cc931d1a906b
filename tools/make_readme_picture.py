#!/usr/bin/env python3
"""The README picture: mean curvature near an extraordinary vertex, plain
Catmull-Clark next to the tuned rule, rendered by tools/render_glb.cpp.

Steps (everything from the real tool output, nothing retouched):
  1. builds tools/render_glb.cpp (c++ and zlib);
  2. finds the vertex's limit point and normal with `ccsmooth eval` (P at
     the vertex's ptex corner, the normal from Su x Sv just inside);
  3. `ccsmooth tessellate MESH --level L --curvature --curvature-range LO:HI
     --scheme S` for S = cc and tuned (one colour range for both);
  4. renders both .glb files with one camera looking at the vertex, side by
     side, into one PNG.
Usage:
  python3 tools/make_readme_picture.py [--tool build/cli/ccsmooth]
      [--mesh examples/ev_cage.obj] [--vertex 116] [--level 6]
      [--range 0.2:2.0] [--distance 0.45] [--tilt 25] [--fov 40]
      [--size 460 400] [--out docs/ev_curvature.png]
"""
import argparse
import math
import os
import subprocess
import sys
import tempfile


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def unit(a):
    n = math.sqrt(sum(x * x for x in a))
    return tuple(x / n for x in a)


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--tool", default=os.path.join(root, "build", "cli", "ccsmooth"))
    ap.add_argument("--mesh", default=os.path.join(root, "examples", "ev_cage.obj"))
    ap.add_argument("--vertex", type=int, default=116, help="0-based input vertex")
    ap.add_argument("--level", type=int, default=6)
    ap.add_argument("--range", default="0.2:2.0", help="mean curvature LO:HI of the colour map")
    ap.add_argument("--distance", type=float, default=0.45, help="eye distance from the vertex")
    ap.add_argument("--tilt", type=float, default=25.0, help="degrees between view and normal")
    ap.add_argument("--fov", type=float, default=40.0)
    ap.add_argument("--size", type=int, nargs=2, default=[460, 400])
    ap.add_argument("--schemes", default="cc,tuned")
    ap.add_argument("--out", default=os.path.join(root, "docs", "ev_curvature.png"))
    a = ap.parse_args()

    tmp = tempfile.mkdtemp(prefix="ccs_picture_")
    renderer = os.path.join(tmp, "render_glb")
    subprocess.run(["c++", "-O2", "-std=c++17", os.path.join(root, "tools", "render_glb.cpp"), "-lz", "-o",
                    renderer], check=True)

    # The vertex's ptex corner: the first quad that has it (ptex face = face
    # index when every face is a quad; n-gons are not handled here).
    faces = []
    with open(a.mesh) as f:
        for line in f:
            w = line.split()
            if w and w[0] == "f":
                faces.append([int(x.split("/")[0]) - 1 for x in w[1:]])
    if any(len(q) != 4 for q in faces):
        sys.exit("make_readme_picture: the mesh must be all quads")
    face, corner = next((i, q.index(a.vertex)) for i, q in enumerate(faces) if a.vertex in q)
    valence = sum(q.count(a.vertex) for q in faces)
    uv = [(0, 0), (1, 0), (1, 1), (0, 1)][corner]
    eps = 1e-3
    inside = (abs(uv[0] - eps), abs(uv[1] - eps))
    out = subprocess.run([a.tool, "eval", a.mesh, "--scheme", "tuned"], check=True, capture_output=True, text=True,
                         input="%d %r %r\n%d %r %r\n" % (face, uv[0], uv[1], face, inside[0], inside[1])).stdout
    rows = [list(map(float, l.split())) for l in out.splitlines()]
    P = tuple(rows[0][0:3])
    N = unit(cross(rows[1][3:6], rows[1][6:9]))
    # Eye: along the normal, tilted towards a tangent direction.
    t = unit(cross(N, (0.0, 0.0, 1.0)) if abs(N[2]) < 0.9 else cross(N, (1.0, 0.0, 0.0)))
    th = math.radians(a.tilt)
    d = tuple(math.cos(th) * n + math.sin(th) * x for n, x in zip(N, t))
    eye = tuple(p + a.distance * x for p, x in zip(P, d))
    up = unit(cross(t, d))

    glbs = []
    for s in a.schemes.split(","):
        g = os.path.join(tmp, "%s.glb" % s)
        subprocess.run([a.tool, "tessellate", a.mesh, "-o", g, "--level", str(a.level), "--curvature",
                        "--curvature-range", a.range, "--scheme", s, "--quiet"], check=True)
        glbs.append(g)
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    cmd = [renderer, a.out, "--size", str(a.size[0]), str(a.size[1]), "--eye"] + ["%.9g" % x for x in eye] + \
          ["--target"] + ["%.9g" % x for x in P] + ["--up"] + ["%.9g" % x for x in up] + \
          ["--fov", str(a.fov)] + glbs
    subprocess.run(cmd, check=True)
    print("vertex %d (valence %d) at %s, normal %s; %s: %s (%d bytes)" % (
        a.vertex, valence, ", ".join("%.4f" % x for x in P), ", ".join("%.4f" % x for x in N), a.schemes, a.out,
        os.path.getsize(a.out)))
    for g in glbs:
        os.remove(g)
    os.remove(renderer)
    os.rmdir(tmp)


if __name__ == "__main__":
    main()
