#!/usr/bin/python3
"""crack-2d plots and summary from what crater-post wrote into DIR/c<n>/ for each level.

usage: crack_2d.py [--mirror-x0] DIR LEVEL [LEVEL ...]
LEVEL: cells per mm, the run DIR/c<LEVEL>; --mirror-x0: the side x = 0 is a mirror (the
crack's bend is measured on the whole crack, its markers and their images).
For each level reads DIR/c<n>/summary.json (metrics.cracks, metrics.fragments,
metrics.conservation, wall time), cracks.csv (every crack marker at every checkpoint) and
the bodies' outlines from the ParaView fronts (paraview/*_fronts.vtu, read by meshio; the
fronts of a checkpoint are stored sorted by name, so the bodies are the names that no
crack of that time takes); draws DIR/paths_c<n>.png (the crack paths over the outlines at
several times, one panel each) and DIR/paths.png (the final paths of every level over
each other), measures each crack's bend (the largest distance of its markers from the
chord between the ends of its centreline, in cells and mm; bend()) and writes DIR/summary.json and
DIR/summary.md: per level the cracks (count, lengths, bend, self-crossings), the fragments and the
conservation errors.
"""
import csv
import json
import math
import os
import sys
import xml.etree.ElementTree as ET

import numpy as np


def read_cracks(path):
    """cracks.csv as {time: {crack: (body, x[], y[])}} (markers in their stored order)."""
    out = {}
    with open(path) as f:
        for r in csv.DictReader(f):
            t = float(r["time_s"])
            c = out.setdefault(t, {}).setdefault(r["crack"], [r["body"], [], []])
            c[1].append(float(r["x_m"]))
            c[2].append(float(r["y_m"]))
    return {t: {k: (v[0], np.array(v[1]), np.array(v[2])) for k, v in cs.items()} for t, cs in out.items()}


def read_outlines(post, bodies, crack_times):
    """The bodies' surface fronts per checkpoint time from the .pvd's fronts files:
    {time: {body: [(x[], y[]) per loop]}}."""
    import meshio
    pvd = [f for f in os.listdir(os.path.join(post, "paraview")) if f.endswith(".pvd")][0]
    root = ET.parse(os.path.join(post, "paraview", pvd)).getroot()
    out = {}
    for ds in root.iter("DataSet"):
        name = ds.get("file")
        if not name.endswith("_fronts.vtu"):
            continue
        t = float(ds.get("timestep"))
        m = meshio.read(os.path.join(post, "paraview", name))
        cracks = crack_times.get(nearest(t, crack_times), {}) if crack_times else {}
        names = sorted(list(bodies) + list(cracks))
        front = m.point_data["front"].ravel()
        loops = {}
        for k, n in enumerate(names):
            if n in bodies:
                sel = front == k
                loops.setdefault(n, []).append((m.points[sel, 0], m.points[sel, 1]))
        out[t] = loops
    return out


def nearest(t, d):
    if not d:
        return None
    best = min(d, key=lambda s: abs(s - t))
    return best if abs(best - t) <= 1e-3 * max(abs(t), 1e-12) + 1e-15 else None


def bend(x, y, h, mirror_x0, centreline=None):
    """How far the crack's path departs from a straight line: (chord, bend, band), m.
    A crack is a closed loop around its two faces, and a band of failed vertices may leave
    it a ladder of loops some cells thick, so the path is its centreline: the markers
    binned a cell wide along their principal direction, the mean offset across it per bin.
    The chord joins the centreline's two ends; bend is the centreline's largest distance
    from it, band the largest spread of the markers across the direction within a bin (the
    crack's own thickness, opening included). mirror_x0: the side x = 0 is a mirror (the
    markers of a crack that comes within a cell of it and their images there make the
    whole crack). centreline: a
    list that gets the centreline's points (x[], y[])."""
    if mirror_x0 and len(x) and x.min() < h:  # a crack that reaches the mirror goes on beyond it
        keep = x >= 0
        x, y = np.concatenate([x[keep], -x[keep]]), np.concatenate([y[keep], y[keep]])
    if len(x) < 3:
        return 0.0, 0.0, 0.0
    cx, cy = x.mean(), y.mean()
    w, v = np.linalg.eigh(np.cov(np.vstack([x - cx, y - cy])))
    tx, ty = v[:, -1]
    s, d = (x - cx) * tx + (y - cy) * ty, -(x - cx) * ty + (y - cy) * tx
    k = np.floor((s - s.min()) / h).astype(int)
    cs, cd, band = [], [], 0.0
    for b in np.unique(k):
        sel = k == b
        cs.append(s[sel].mean())
        cd.append(d[sel].mean())
        band = max(band, float(d[sel].max() - d[sel].min()))
    cs, cd = np.array(cs), np.array(cd)
    if centreline is not None:
        centreline.append((cx + cs * tx - cd * ty, cy + cs * ty + cd * tx))
    ex, ey = cs[-1] - cs[0], cd[-1] - cd[0]
    L = math.hypot(ex, ey)
    if L == 0:
        return 0.0, 0.0, band
    dist = np.abs((cs - cs[0]) * ey - (cd - cd[0]) * ex) / L
    return L, float(dist.max()), band


def level_figures(post, n, mirror_x0):
    s = json.load(open(os.path.join(post, "summary.json")))
    lv = s["levels"][-1]
    m = lv["metrics"]
    h_mm = lv["h"] * 1e3 if isinstance(lv["h"], (int, float)) else min(lv["h"]) * 1e3
    times = read_cracks(os.path.join(post, "cracks.csv"))
    last = times[max(times)] if times else {}
    cracks = []
    for c in m["cracks"]["list"]:
        body, x, y = last.get(c["name"], (c["body"], np.array([]), np.array([])))
        L, b, band = bend(x, y, h_mm * 1e-3, mirror_x0)
        cracks.append({"name": c["name"], "length_mm": c["length_mm"], "opening_mm": c["opening_mm"],
                       "markers": c["markers"], "nucleation_time_us": c["nucleation_time_us"],
                       "chord_mm": L * 1e3, "bend_mm": b * 1e3, "bend_cells": b * 1e3 / h_mm,
                       "band_mm": band * 1e3, "self_crossings": c.get("self_crossings", 0)})
    cons = m["conservation"]
    frag = m["fragments"]
    return {
        "cells_per_mm": n, "cells": lv["cells"], "h_mm": h_mm, "steps": lv["steps"], "wall_s": lv["wall_s"],
        "time_us": m["cracks"]["time_s"] * 1e6 if m["cracks"]["time_s"] is not None else None,
        "crack_count": m["cracks"]["count"], "total_length_mm": m["cracks"]["total_length_mm"], "cracks": cracks,
        "self_crossings": m["cracks"].get("self_crossings", 0),
        "fragments": {b: v["count"] for b, v in frag["per_body"].items()},
        "fragment_list": [{k: f[k] for k in ("body", "cells", "mass_kg", "u_m_s", "v_m_s") if k in f}
                          for f in frag["list"]],
        "mass_pct": cons["mass_pct"], "mass_pct_max_abs": cons["mass_pct_max_abs"],
        "energy_pct": cons["energy_pct"], "energy_pct_max_abs": cons["energy_pct_max_abs"],
        "momentum_y_pct": cons.get("momentum_z_pct"), "momentum_x_pct": cons.get("momentum_x_pct"),
    }, times, set(frag["per_body"])


def draw_level(plt, post, out_png, n, times, bodies, h, mirror_x0, panels=4):
    outlines = read_outlines(post, bodies, times)
    ts = sorted(outlines)
    with_cracks = [t for t in ts if nearest(t, times) is not None and times[nearest(t, times)]]
    first = with_cracks[0] if with_cracks else ts[-1]
    # Panels: the first checkpoint with a crack, the last, and evenly between them.
    picks = sorted(set([ts[min(range(len(ts)), key=lambda k: abs(ts[k] - tt))]
                        for tt in np.linspace(first, ts[-1], panels)]))
    fig, axes = plt.subplots(len(picks), 1, figsize=(7, 2.3 * len(picks)), sharex=True, squeeze=False)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for ax, t in zip(axes[:, 0], picks):
        for b, loops in outlines[t].items():
            for x, y in loops:
                ax.plot(x * 1e3, y * 1e3, ".", ms=0.8, color="0.45")
        cs = times.get(nearest(t, times), {})
        for k, (name, (body, x, y)) in enumerate(sorted(cs.items())):
            xx, yy = np.append(x, x[:1]) * 1e3, np.append(y, y[:1]) * 1e3
            ax.plot(xx, yy, "-", lw=1.0, color=colours[k % len(colours)])
            line = []
            bend(x, y, h, mirror_x0, line)
            for cx, cy in line:
                keep = cx >= 0 if mirror_x0 else np.ones(len(cx), bool)  # the half in the grid
                ax.plot(cx[keep] * 1e3, cy[keep] * 1e3, "k-", lw=0.7)
        ax.set_aspect("equal")
        ax.set_ylabel("y (mm)")
        ax.set_title("t = %.2f us: %d crack%s" % (t * 1e6, len(cs), "" if len(cs) == 1 else "s"), fontsize=9)
    axes[-1, 0].set_xlabel("x (mm)")
    fig.suptitle("crack-2d, %d cells per mm: crack loops (colour), their centrelines (black), the bodies' outlines (grey)"
                 % n, fontsize=8)
    fig.tight_layout()
    fig.savefig(out_png, dpi=130)
    plt.close(fig)


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    args = sys.argv[1:]
    mirror_x0 = "--mirror-x0" in args
    args = [a for a in args if a != "--mirror-x0"]
    out, levels = args[0], [int(a) for a in args[1:]]
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    rows, finals = [], []
    for n in levels:
        post = os.path.join(out, "c%d" % n, "post")
        fig, times, bodies = level_figures(post, n, mirror_x0)
        rows.append(fig)
        draw_level(plt, post, os.path.join(out, "paths_c%d.png" % n), n, times, bodies, fig["h_mm"] * 1e-3, mirror_x0)
        finals.append((n, times[max(times)] if times else {}, read_outlines(post, bodies, times)))
    fig, ax = plt.subplots(figsize=(7, 3.5))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for k, (n, cs, outlines) in enumerate(finals):
        t = max(outlines)
        for b, loops in outlines[t].items():
            for x, y in loops:
                ax.plot(x * 1e3, y * 1e3, ".", ms=0.6, color=colours[k % len(colours)], alpha=0.4)
        for j, (name, (body, x, y)) in enumerate(sorted(cs.items())):
            ax.plot(np.append(x, x[:1]) * 1e3, np.append(y, y[:1]) * 1e3, "-", lw=1.0, color=colours[k % len(colours)],
                    label="%d cells/mm" % n if j == 0 else None)
    ax.set_aspect("equal")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.set_title("crack-2d at the end: the crack paths of every level", fontsize=9)
    if any(cs for _, cs, _ in finals):
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "paths.png"), dpi=130)
    plt.close(fig)
    json.dump({"case": "crack-2d", "levels": rows}, open(os.path.join(out, "summary.json"), "w"), indent=1)
    with open(os.path.join(out, "summary.md"), "w") as f:
        f.write("| cells/mm | cells | steps | wall (s) | cracks | total length (mm) | longest: length, chord, bend (mm), bend (cells), band (mm) "
                "| self-crossings | fragments | mass % | energy % | momentum y % |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n")
        for r in rows:
            lg = max(r["cracks"], key=lambda c: c["length_mm"]) if r["cracks"] else None
            f.write("| %d | %s | %d | %.1f | %d | %.3f | %s | %d | %s | %.3f | %.2f | %.2f |\n" % (
                r["cells_per_mm"], "x".join(map(str, r["cells"])), r["steps"], r["wall_s"], r["crack_count"],
                r["total_length_mm"],
                "%.3f, %.3f, %.3f, %.1f, %.3f" % (lg["length_mm"], lg["chord_mm"], lg["bend_mm"], lg["bend_cells"],
                                                 lg["band_mm"]) if lg else "-", r["self_crossings"],
                ", ".join("%s %d" % kv for kv in sorted(r["fragments"].items())), r["mass_pct"], r["energy_pct"],
                r["momentum_y_pct"] or 0.0))
    print(open(os.path.join(out, "summary.md")).read(), end="")


if __name__ == "__main__":
    main()
