#!/usr/bin/python3
"""make spall's table and pictures from what crater-post wrote into DIR.

usage: spall.py DIR PAPER_TABLE4_CSV
Reads DIR/summary.json (per level: metrics.crater figures of postprocess/metrics/crater.hpp,
metrics.conservation, wall time, cell updates per second, interface tracking share) and
DIR/crater_<nx>x<ny>.csv (the target's outline, cracks, failed vertices and the
projectile's remains at the last checkpoint); writes
  DIR/table4.csv      feature, quantity, experiment_mm, crater_mm (finest level), paper_mm,
                      error_pct (against the experiment), one row per letter a-f
  DIR/levels.csv      per level: cell size, wall time, cell updates/s, every dimension,
                      the conservation errors
  DIR/plate.png       the damaged plate at the finest level with its dimension lines
  DIR/dimensions.png  the dimensions against cell size and against wall time
The letters a-f are marked on the paper's figure 6(a), which its text does not define;
the mapping adopted here (MAPPING) is argued from the values of table 4: a crater that is
about hemispherical (depth 5.9 mm, radius 7.5 mm), a lip of 1.4 mm, and a plate of 12.5 mm
whose crater floor (5.9 mm deep), ligament (4.2), spall crack and spalled layer (4.8) add
up to the plate plus its bulge and the crack's opening (14.9 mm).
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# letter -> (crater-post figure, what it is)
MAPPING = {
    "a": ("crater_depth_mm", "crater depth below the struck face"),
    "b": ("crater_radius_mm", "crater radius at the struck face"),
    "c": ("spall_layer_mm", "thickness of the spalled layer (on the axis)"),
    "d": ("ligament_mm", "ligament between crater floor and spall crack (on the axis)"),
    "e": ("lip_height_mm", "height of the crater lip above the struck face"),
    "f": ("spall_radius_mm", "radius of the spall crack"),
}
DIMENSIONS = ["crater_depth_mm", "crater_radius_mm", "hole_radius_mm", "lip_height_mm", "rear_bulge_mm", "spall_radius_mm",
              "spall_layer_mm", "ligament_mm", "spall_opening_mm"]


def num(v):
    return float(v) if isinstance(v, (int, float)) else math.nan


def read_paper(path):
    rows = {}
    with open(path) as f:
        for r in csv.DictReader(line for line in f if not line.startswith("#")):
            rows[r["feature"]] = (float(r["experiment_mm"]), float(r["paper_front_tracking_mm"]))
    return rows


def read_geometry(path):
    parts = {}
    with open(path) as f:
        for r in csv.DictReader(f):
            parts.setdefault(r["part"], []).append((float(r["r_mm"]), float(r["z_mm"])))
    return parts


def draw_plate(path, parts, m, title):
    fig, ax = plt.subplots(figsize=(7, 6))
    for name, pts in parts.items():
        r = [p[0] for p in pts]
        z = [p[1] for p in pts]
        if name == "failed":
            ax.plot(r, z, "s", ms=2, color="tab:red", label="failed material")
        elif name.startswith("crack"):
            ax.plot(r + r[:1], z + z[:1], "-", color="tab:red", lw=1, label=name)
        elif name.startswith("other:"):
            ax.plot(r, z, "-", color="tab:green", lw=1, label=name[6:])
        else:
            ax.plot(r, z, "-", color="k", lw=1, label="target")

    def dim(x0, y0, x1, y1, label):
        if not all(math.isfinite(v) for v in (x0, y0, x1, y1)):
            return
        ax.annotate("", xy=(x1, y1), xytext=(x0, y0), arrowprops=dict(arrowstyle="<->", color="tab:blue"))
        ax.text(0.5 * (x0 + x1) + 0.2, 0.5 * (y0 + y1), label, color="tab:blue", fontsize=8)

    z_top = m["z_top"]
    depth, radius, lip = num(m.get("crater_depth_mm")), num(m.get("crater_radius_mm")), num(m.get("lip_height_mm"))
    dim(0.3, z_top, 0.3, z_top - depth, "a: depth %.2f" % depth)
    dim(0.0, z_top + 0.3, radius, z_top + 0.3, "b: radius %.2f" % radius)
    dim(num(m.get("lip_radius_mm")) + 0.6, z_top, num(m.get("lip_radius_mm")) + 0.6, z_top + lip, "e: lip %.2f" % lip)
    rear = num(m.get("rear_face_axis_mm"))
    layer, lig = num(m.get("spall_layer_mm")), num(m.get("ligament_mm"))
    floor = z_top - num(m.get("crater_floor_axis_mm"))
    dim(1.0, rear, 1.0, rear + layer, "c: layer %.2f" % layer)
    dim(1.6, floor, 1.6, floor - lig, "d: ligament %.2f" % lig)
    sr = num(m.get("spall_radius_mm"))
    dim(0.0, rear + layer - 0.4, sr, rear + layer - 0.4, "f: spall radius %.2f" % sr)
    if m.get("perforated"):
        # A perforated plate: its hole's narrowest radius at mid-thickness, and the word.
        hole = num(m.get("hole_radius_mm"))
        mid = 0.5 * (z_top + num(m.get("rear_face_z_mm")))
        dim(0.0, mid, hole, mid, "hole radius %.2f" % hole)
        title += ", perforated"
    ax.set_xlim(0, 14)
    ax.set_aspect("equal")
    ax.set_xlabel("r (mm)")
    ax.set_ylabel("z (mm)")
    ax.set_title(title, fontsize=9)
    handles, labels = ax.get_legend_handles_labels()
    seen = {}
    for h, l in zip(handles, labels):
        seen.setdefault(l, h)
    ax.legend(seen.values(), seen.keys(), fontsize=7, loc="lower right")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: spall.py DIR PAPER_TABLE4_CSV")
    out, paper_path = sys.argv[1], sys.argv[2]
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    levels = summary["levels"]
    if not levels:
        sys.exit("spall.py: no level in %s/summary.json" % out)
    paper = read_paper(paper_path)
    rows = []
    for lv in levels:
        m = lv["metrics"]
        c = m.get("conservation", {})
        row = {"h_mm": 1e3 * lv["h"], "cells": "x".join(str(n) for n in lv["cells"]), "wall_s": lv["wall_s"],
               "cell_updates_per_s": lv["cell_updates_per_s"],
               "interface_tracking_share_pct": lv.get("interface_tracking_share_pct", math.nan),
               "mass_pct": num(c.get("mass_pct")), "energy_pct": num(c.get("energy_pct")),
               "momentum_z_pct": num(c.get("momentum_z_pct"))}
        for k in DIMENSIONS:
            row[k] = num(m.get(k))
        rows.append(row)
    with open(os.path.join(out, "levels.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        for r in rows:
            w.writerow({k: ("%.6g" % v if isinstance(v, float) else v) for k, v in r.items()})
    finest = levels[-1]["metrics"]
    with open(os.path.join(out, "table4.csv"), "w", newline="") as f:
        f.write("# Table 4 of Wu et al. 2014 against crater's finest level (%s mm); the letters' mapping: "
                "pipelines/spall/spall.py MAPPING\n" % ("%.4g" % rows[-1]["h_mm"]))
        w = csv.writer(f)
        w.writerow(["feature", "quantity", "experiment_mm", "crater_mm", "paper_mm", "error_pct"])
        for letter, (key, _) in MAPPING.items():
            exp, pap = paper.get(letter, (math.nan, math.nan))
            v = num(finest.get(key))
            err = 100 * (v - exp) / exp if math.isfinite(v) and exp else math.nan
            w.writerow([letter, key, exp, "%.4f" % v, pap, "%.2f" % err])
    # The plate at the finest level.
    lv = levels[-1]
    geo = os.path.join(out, "crater_%dx%d.csv" % tuple(lv["cells"]))
    if os.path.exists(geo):
        parts = read_geometry(geo)
        m = dict(finest)
        m["z_top"] = num(finest.get("struck_face_z_mm"))
        draw_plate(os.path.join(out, "plate.png"), parts, m,
                   "h = %.3g mm, t = %.3g us" % (rows[-1]["h_mm"], 1e6 * num(finest.get("end_time_s"))))
    # Dimensions against cell size and wall time.
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for key in DIMENSIONS:
        ys = [r[key] for r in rows]
        if not any(math.isfinite(y) for y in ys):
            continue
        axes[0].plot([r["h_mm"] for r in rows], ys, "o-", label=key)
        axes[1].plot([r["wall_s"] for r in rows], ys, "o-", label=key)
    for letter, (key, _) in MAPPING.items():
        exp = paper.get(letter, (math.nan,))[0]
        if math.isfinite(exp):
            axes[0].axhline(exp, ls=":", lw=0.7, color="gray")
            axes[0].text(rows[0]["h_mm"], exp, " " + letter, fontsize=7, color="gray")
    axes[0].set_xlabel("cell size (mm)")
    axes[0].invert_xaxis()
    axes[1].set_xlabel("wall time (s)")
    axes[1].set_xscale("log")
    for ax in axes:
        ax.set_ylabel("mm")
        ax.grid(alpha=0.3)
    axes[1].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "dimensions.png"), dpi=110)
    plt.close(fig)
    print("spall: %d levels; table4.csv:" % len(rows))
    with open(os.path.join(out, "table4.csv")) as f:
        print(f.read().rstrip())


if __name__ == "__main__":
    main()
