#!/usr/bin/python3
"""Adds a crack to a multimaterial checkpoint, as the solver stores one (core/front.hpp):
/fronts/<body>.crack<NNNN> with the attributes body, closed = 1, ends_on_axis = 0,
crack = 1, and a per-marker nucleation_time. The crack is a thin rectangle, a closed
counter-clockwise loop from x0 to x1 (m) with faces at y0 -+ width/2, markers about
`spacing` apart. The body's level set is left as it was: the solver's next checkpoint
writes the one of its fronts (MultiModel::project(s, true))."""
import argparse

import h5py
import numpy as np

p = argparse.ArgumentParser()
p.add_argument("checkpoint")
p.add_argument("--body", required=True)
p.add_argument("--number", type=int, default=1)
p.add_argument("--x", type=float, nargs=2, required=True, metavar=("X0", "X1"))
p.add_argument("--y", type=float, required=True)
p.add_argument("--width", type=float, required=True)
p.add_argument("--spacing", type=float, required=True)
p.add_argument("--nucleation-time", type=float, required=True, help="the earliest marker's (s); the others later")
a = p.parse_args()


def edge(p0, p1):
    """Markers from p0 towards p1, p1 left out (the next edge starts there)."""
    n = max(1, int(np.ceil(np.hypot(p1[0] - p0[0], p1[1] - p0[1]) / a.spacing)))
    t = np.arange(n) / n
    return p0[0] + t * (p1[0] - p0[0]), p0[1] + t * (p1[1] - p0[1])


x0, x1 = a.x
lo, hi = a.y - 0.5 * a.width, a.y + 0.5 * a.width
corners = [(x0, lo), (x1, lo), (x1, hi), (x0, hi)]  # counter-clockwise
parts = [edge(corners[k], corners[(k + 1) % 4]) for k in range(4)]
x = np.concatenate([q[0] for q in parts])
y = np.concatenate([q[1] for q in parts])
# Nucleated at the middle first, later towards the ends (a crack growing both ways).
mid = 0.5 * (x0 + x1)
nucleation = a.nucleation_time * (1.0 + np.abs(x - mid) / (x1 - x0))

with h5py.File(a.checkpoint, "r+") as f:
    g = f["fronts"].create_group(f"{a.body}.crack{a.number:04d}")
    g.attrs.create("body", np.bytes_(a.body))  # a fixed-length string, as the solver writes it
    for key, value in (("closed", 1), ("ends_on_axis", 0), ("crack", 1)):
        g.attrs[key] = np.array([value], dtype=np.int64)
    opts = dict(chunks=True, maxshape=(None,), fletcher32=True)
    g.create_dataset("x", data=x, **opts)
    g.create_dataset("y", data=y, **opts)
    g.create_group("attributes").create_dataset("nucleation_time", data=nucleation, **opts)
print(f"added {a.body}.crack{a.number:04d}: {len(x)} markers")
