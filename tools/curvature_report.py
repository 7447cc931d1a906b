#!/usr/bin/env python3
"""Curvature comparison of the rules cc, paper (default delta*(n)) and tuned
near the extraordinary vertices of a cage, from `ccsmooth curvature`.

Runs `ccsmooth curvature MESH --scheme S --levels N` for the three rules and
writes
  * a markdown table: per valence, the growth per level of max |K| and
    max |H| over levels FROM..N, (max(N)/max(FROM))^(1/(N-FROM)), for the
    three rules at one vertex of that valence: the one where the tuned
    rule's growth is furthest from 1 (its worst case); and max |K|, max |H|
    in bands 1 and N there;
  * a PNG: max |K| and max |H| per level band against the level at those
    vertices, every rule.

Not needed to build or test ccsmooth; needs matplotlib.
Usage:
  python3 tools/curvature_report.py [--tool build/cli/ccsmooth]
      [--mesh examples/ev_cage.obj] [--levels 40] [--from 30]
      [--png docs/curvature_growth.png] [--markdown docs/curvature_table.md]
"""
import argparse
import csv
import io
import os
import subprocess
import sys

SCHEMES = [("cc", "plain CC"), ("paper", "paper, δ*(n)"), ("tuned", "tuned")]


def run(tool, mesh, scheme, levels):
    out = subprocess.run([tool, "curvature", mesh, "--scheme", scheme, "--levels", str(levels), "--quiet"],
                         check=True, capture_output=True, text=True).stdout
    points = {}
    for r in csv.DictReader(io.StringIO(out)):
        key = (r["target"], int(r["index"]))
        p = points.setdefault(key, {"valence": int(r["valence"]), "delta": r["delta"], "K": {}, "H": {}})
        p["K"][int(r["level"])] = float(r["max_abs_K"])
        p["H"][int(r["level"])] = float(r["max_abs_H"])
    return points


def growth(p, what, a, b):
    return (p[what][b] / p[what][a]) ** (1.0 / (b - a))


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(here)
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--tool", default=os.path.join(root, "build", "cli", "ccsmooth"))
    ap.add_argument("--mesh", default=os.path.join(root, "examples", "ev_cage.obj"))
    ap.add_argument("--levels", type=int, default=40)
    ap.add_argument("--from", dest="first", type=int, default=30)
    ap.add_argument("--png", default=os.path.join(root, "docs", "curvature_growth.png"))
    ap.add_argument("--markdown", default=os.path.join(root, "docs", "curvature_table.md"))
    a = ap.parse_args()
    if not (1 <= a.first < a.levels):
        sys.exit("--from must be in 1..levels-1")

    data = {s: run(a.tool, a.mesh, s, a.levels) for s, _ in SCHEMES}
    valences = sorted({p["valence"] for p in data["tuned"].values()})
    count = {n: sum(1 for p in data["tuned"].values() if p["valence"] == n) for n in valences}

    # Table.
    F, L = a.first, a.levels
    lines = []
    lines.append("Growth per level of max |K| / max |H| along rays towards the vertex, "
                 "levels %d→%d, (max(%d)/max(%d))^(1/%d), from `ccsmooth curvature %s --levels %d`, "
                 "at the vertex of each valence where the tuned rule's growth is furthest from 1:"
                 % (F, L, L, F, L - F, os.path.relpath(a.mesh, root), L))
    lines.append("")
    lines.append("| n | vertex (of) | δ*(n) | plain CC | paper, δ*(n) | tuned |")
    lines.append("|---|---|---|---|---|---|")
    chosen = {}
    for n in valences:
        keys = [k for k, p in data["tuned"].items() if p["valence"] == n]
        chosen[n] = max(keys, key=lambda k: max(abs(growth(data["tuned"][k], w, F, L) - 1) for w in "KH"))
    for n in valences:
        cells = []
        delta = ""
        for s, _ in SCHEMES:
            w = data[s][chosen[n]]
            gk, gh = growth(w, "K", F, L), growth(w, "H", F, L)
            if s == "tuned":
                dev = max(abs(gk - 1), abs(gh - 1))
                cells.append("%.6f / %.6f (\\|g − 1\\| ≤ %.1e)" % (gk, gh, dev))
            else:
                cells.append("%.4f / %.4f" % (gk, gh))
            if s == "paper":
                delta = "%.4f" % float(w["delta"])
        lines.append("| %d | %s %d (%d) | %s | %s |" % (n, chosen[n][0], chosen[n][1], count[n], delta,
                                                      " | ".join(cells)))
    lines.append("")
    lines.append("max |K| / max |H| in level band %d at the same vertices (band 1 for scale):" % L)
    lines.append("")
    lines.append("| n | plain CC | paper, δ*(n) | tuned |")
    lines.append("|---|---|---|---|")
    for n in valences:
        cells = []
        for s, _ in SCHEMES:
            w = data[s][chosen[n]]
            cells.append("%.3g / %.3g (band 1: %.3g / %.3g)" % (w["K"][L], w["H"][L], w["K"][1], w["H"][1]))
        lines.append("| %d | %s |" % (n, " | ".join(cells)))
    text = "\n".join(lines) + "\n"
    os.makedirs(os.path.dirname(os.path.abspath(a.markdown)), exist_ok=True)
    with open(a.markdown, "w") as f:
        f.write(text)
    sys.stdout.write(text)

    # Plot.
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(11, 4.6), dpi=100)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    styles = {"cc": ":", "paper": "--", "tuned": "-"}
    levels = list(range(1, L + 1))
    for i, n in enumerate(valences):
        key = chosen[n]
        for s, label in SCHEMES:
            p = data[s][key]
            for ax, what in zip(axes, ("K", "H")):
                ax.semilogy(levels, [p[what][m] for m in levels], styles[s], color=colours[i % len(colours)],
                            linewidth=1.4, label="valence %d" % n if s == "tuned" else None)
    for ax, what, name in zip(axes, ("K", "H"), ("Gaussian", "mean")):
        ax.set_xlabel("level band m (parameter distance 2^-m from the vertex)")
        ax.set_ylabel("max |%s| in band m" % what)
        ax.set_title("%s curvature towards the vertex" % name)
        ax.grid(True, which="major", alpha=0.3)
    handles, labels = axes[0].get_legend_handles_labels()
    from matplotlib.lines import Line2D
    for s, label in SCHEMES:
        handles.append(Line2D([], [], linestyle=styles[s], color="black", linewidth=1.4))
        labels.append(label)
    fig.legend(handles, labels, loc="center right", fontsize=8, ncol=1, frameon=False)
    fig.suptitle("%s: dotted plain CC, dashed paper at δ*(n), solid tuned" % os.path.basename(a.mesh), fontsize=10)
    fig.tight_layout(rect=(0, 0, 0.86, 0.95))
    os.makedirs(os.path.dirname(os.path.abspath(a.png)), exist_ok=True)
    fig.savefig(a.png)
    print("wrote %s (%d bytes) and %s" % (a.png, os.path.getsize(a.png), a.markdown), file=sys.stderr)


if __name__ == "__main__":
    main()
