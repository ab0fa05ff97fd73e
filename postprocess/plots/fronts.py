#!/usr/bin/python3
"""Marker fronts of a run over time, one colour per frame (Debian's python3), read through
meshio from the fronts files crater-post writes (paraview/<case>_NNNN_fronts.vtu).
  fronts.py -o OUT.png --box X0 X1 Y0 Y1 --frame TIME FILE.vtu [--frame TIME FILE.vtu ...]"""
import argparse

import matplotlib
import meshio

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402
import numpy as np  # noqa: E402


def read(path):
    """The fronts of one file: per front index, the list of its links as point pairs."""
    m = meshio.read(path)
    pts = m.points[:, :2]
    fronts = {}
    for block, ids in zip(m.cells, m.cell_data.get("front", [])):
        if block.type != "line":
            continue
        for (a, b), f in zip(block.data, np.ravel(ids)):
            fronts.setdefault(int(f), []).append((pts[a], pts[b]))
    return fronts


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("-o", "--output", required=True)
    ap.add_argument("--title", default="")
    ap.add_argument("--box", nargs=4, type=float, required=True)
    ap.add_argument("--frame", nargs=2, action="append", metavar=("TIME", "FILE"), required=True)
    ap.add_argument("--max-frames", type=int, default=6)
    a = ap.parse_args()
    frames = [(float(t), f) for t, f in a.frame]
    if len(frames) > a.max_frames:  # first, last, and evenly spaced between
        idx = np.unique(np.linspace(0, len(frames) - 1, a.max_frames).round().astype(int))
        frames = [frames[i] for i in idx]
    fig, ax = plt.subplots(figsize=(6, 6))
    colors = plt.cm.viridis(np.linspace(0, 1, len(frames)))
    for c, (t, path) in zip(colors, frames):
        # The links as one collection of segments per frame (their order is not needed).
        seg = [[p, q] for links in read(path).values() for p, q in links]
        ax.add_collection(LineCollection(seg, colors=[c], linewidths=1.0))
        ax.plot([], [], "-", color=c, lw=1.0, label=f"t = {t:.4g} s")
    x0, x1, y0, y1 = a.box
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    ax.set_xlabel("x (r) [m]")
    ax.set_ylabel("y (z) [m]")
    ax.set_title(f"{a.title}: marker fronts")
    ax.legend(fontsize=8, loc="best")
    fig.tight_layout()
    fig.savefig(a.output, dpi=120)


if __name__ == "__main__":
    main()
