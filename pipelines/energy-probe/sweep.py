#!/usr/bin/python3
"""make energy-probe: the energy error of the multimaterial free surface, against resolution
and against where the surface lies between two rows of vertices.

An effectively elastic copper rod at 20 m/s on a rigid wall (rz.toml, planar.toml; in
contact.toml inside a copper tube it slides in without friction) has no way to gain or
lose energy: whatever its budget shows after 30 us is the error of the interface treatment. That error depends on the offset of the lateral surface from the last
vertex inside it (the ghost-fluid reflection acts about the surface, the CE/SE elements
straddle it), so each resolution runs the rod with its radius at four offsets,
(k + f) h for f = 1/8, 3/8, 5/8, 7/8, and reports the mean, the smallest and the largest
change. Writes runs/energy-probe/summary.json, levels.csv and summary.txt.

usage: sweep.py --bin BIN --out DIR [--levels 20 40 80] [--geometries rz planar contact] [--set KEY=VALUE ...]
(--set: scene overrides given to crater-pre after the sweep's own, see crater-pre --help)
"""
import argparse
import concurrent.futures as cf
import csv
import json
import math
import os
import subprocess

HERE = os.path.dirname(os.path.abspath(__file__))
WIDTH_MM, HEIGHT_MM, NOMINAL_RADIUS_MM = 10.0, 26.0, 3.81
OFFSETS = (0.125, 0.375, 0.625, 0.875)
GEOMETRIES = ("rz", "planar", "contact")  # the scenes rz.toml, planar.toml, contact.toml


# The keys that hold the rod's radius (r-z) or half width (planar), and the tube's bore.
RADIUS_KEYS = {"rz": ["body.cylinder.radius"], "planar": ["body.cylinder.upper[0]"],
               "contact": ["body.cylinder.radius", "body.tube.lower[0]"]}


def scene_overrides(geometry, n, radius_mm):
    """crater-pre's arguments that make a run of the sweep from its scene."""
    out = ["--set", "grid.cells=[%d, %d]" % (n, n * 26 // 10)]
    for key in RADIUS_KEYS[geometry]:
        out += ["--set", '%s="%.6f mm"' % (key, radius_mm)]
    return out


def run_one(bin_dir, out, extra_sets, geometry, n, f):
    h = WIDTH_MM / n
    radius = (math.floor(NOMINAL_RADIUS_MM / h) + f) * h
    d = os.path.join(out, "%s-n%d-f%03d" % (geometry, n, round(1000 * f)))
    os.makedirs(d, exist_ok=True)
    env = dict(os.environ, OMP_NUM_THREADS="1")
    run = os.path.join(d, "run")
    sets = scene_overrides(geometry, n, radius) + [w for kv in extra_sets for w in ("--set", kv)]
    subprocess.run([os.path.join(bin_dir, "crater-pre"), os.path.join(HERE, geometry + ".toml")] + sets +
                   ["-o", run, "--force", "-q"], check=True, env=env)
    subprocess.run([os.path.join(bin_dir, "crater-solve"), os.path.join(run, "0000.h5"), "-q"],
                   check=True, env=env)
    # crater-post measures: the budget history (budget.csv) and the cost (summary.json).
    post = os.path.join(d, "post")
    subprocess.run([os.path.join(bin_dir, "crater-post"), run, "-o", post, "-q", "--no-vtk", "--no-plot"],
                   check=True, env=env)
    with open(os.path.join(post, "budget.csv")) as fb:
        rows = list(csv.reader(fb))
    b = {name: [float(r[k]) for r in rows[1:]] for k, name in enumerate(rows[0])}
    e, m = b["total_energy_j"], b["total_mass_kg"]
    lv = json.load(open(os.path.join(post, "summary.json")))["levels"][0]
    steps, wall = lv["steps"], lv["wall_s"]
    c = lv["metrics"]["conservation"]
    out = {"geometry": geometry, "cells": [n, n * 26 // 10], "offset": f, "radius_mm": radius,
           "energy_change_pct": float(100 * (e[-1] / e[0] - 1)),
           "energy_change_max_pct": float(100 * max(abs(x / e[0] - 1) for x in e)),
           "mass_change_pct": float(100 * (m[-1] / m[0] - 1)), "steps": steps, "wall_s": wall,
           # The conservation errors, with what left through the open sides and what the
           # wall took (crater-post's metrics.conservation).
           "conservation": {k: c[k] for k in ("mass_pct", "energy_pct", "momentum_z_pct", "energy_pct_max_abs")}}
    if "tubecu_momentum_z_kg_m_s" in b:
        # Frictionless slip: the tube's axial momentum, as a share of the rod's at impact.
        out["tube_axial_momentum_max_pct"] = float(
            100 * max(abs(x) for x in b["tubecu_momentum_z_kg_m_s"]) / abs(b["cu_momentum_z_kg_m_s"][0]))
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--levels", type=int, nargs="+", default=[20, 40, 80])
    ap.add_argument("--geometries", nargs="+", default=list(GEOMETRIES), choices=list(GEOMETRIES))
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="a scene override for crater-pre (repeatable)")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    jobs = [(g, n, f) for g in a.geometries for n in a.levels for f in OFFSETS]
    # Largest first, so that the pool ends together.
    jobs.sort(key=lambda j: -j[1])
    with cf.ThreadPoolExecutor(a.jobs) as pool:
        runs = list(pool.map(lambda j: run_one(a.bin, a.out, a.set, *j), jobs))
    levels = []
    lines = ["energy probe: elastic copper rod, 20 m/s, 30 us; energy change %, offsets f = "
             + ", ".join("%g" % f for f in OFFSETS)]
    for g in a.geometries:
        for n in a.levels:
            rs = sorted((r for r in runs if r["geometry"] == g and r["cells"][0] == n), key=lambda r: r["offset"])
            de = [r["energy_change_pct"] for r in rs]
            lv = {"geometry": g, "cells": rs[0]["cells"], "h_mm": WIDTH_MM / n,
                  "energy_change_mean_pct": sum(de) / len(de), "energy_change_min_pct": min(de),
                  "energy_change_max_pct": max(de),
                  "mass_change_max_pct": max(abs(r["mass_change_pct"]) for r in rs),
                  "conservation_max_abs_pct": {k: max(abs(r["conservation"][k]) for r in rs)
                                               for k in ("mass_pct", "energy_pct", "momentum_z_pct")},
                  "wall_s": sum(r["wall_s"] for r in rs), "runs": rs}
            drag = ""
            if "tube_axial_momentum_max_pct" in rs[0]:
                lv["tube_axial_momentum_max_pct"] = max(r["tube_axial_momentum_max_pct"] for r in rs)
                drag = "  tube axial momentum up to %.1f %% of the rod's" % lv["tube_axial_momentum_max_pct"]
            levels.append(lv)
            cm = lv["conservation_max_abs_pct"]
            lines.append("%-7s %3dx%-3d mean %+.2f  min %+.2f  max %+.2f  (%s)  max |mass| %.4f %%%s"
                         "  conservation error (largest |end| over the offsets): mass %.4f, energy %.3f, momentum_z %.3f %%"
                         % (g, lv["cells"][0], lv["cells"][1], lv["energy_change_mean_pct"], lv["energy_change_min_pct"],
                            lv["energy_change_max_pct"], " ".join("%+.2f" % x for x in de), lv["mass_change_max_pct"],
                            drag, cm["mass_pct"], cm["energy_pct"], cm["momentum_z_pct"]))
    with open(os.path.join(a.out, "summary.json"), "w") as s:
        json.dump({"case": "energy-probe", "offsets": OFFSETS, "levels": levels}, s, indent=2)
    with open(os.path.join(a.out, "levels.csv"), "w") as s:
        s.write("geometry,nx,ny,offset,radius_mm,energy_change_pct,mass_change_pct,steps,wall_s\n")
        for r in sorted(runs, key=lambda r: (r["geometry"], r["cells"][0], r["offset"])):
            s.write("%s,%d,%d,%g,%.6f,%.6f,%.6f,%d,%.3f\n" % (r["geometry"], r["cells"][0], r["cells"][1], r["offset"],
                                                         r["radius_mm"], r["energy_change_pct"], r["mass_change_pct"],
                                                         r["steps"], r["wall_s"]))
    with open(os.path.join(a.out, "summary.txt"), "w") as s:
        s.write("\n".join(lines) + "\n")
    plot(levels, os.path.join(a.out, "energy_vs_h.png"))
    print("\n".join(lines))


def plot(levels, path):
    """Energy change against h per geometry: the mean over the offsets, bars to min and max."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4))
    for g in GEOMETRIES:
        lv = sorted((l for l in levels if l["geometry"] == g), key=lambda l: l["h_mm"])
        h = [l["h_mm"] for l in lv]
        mean = [l["energy_change_mean_pct"] for l in lv]
        lo = [l["energy_change_mean_pct"] - l["energy_change_min_pct"] for l in lv]
        hi = [l["energy_change_max_pct"] - l["energy_change_mean_pct"] for l in lv]
        ax.errorbar(h, mean, yerr=[lo, hi], marker="o", capsize=3, label=g)
    ax.axhline(0.0, color="0.5", lw=0.8)
    ax.set_xscale("log")
    ax.set_xlabel("h (mm)")
    ax.set_ylabel("energy change after 30 us (%)")
    ax.set_title("energy probe: mean over 4 grid offsets, bars min..max")
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


if __name__ == "__main__":
    main()
