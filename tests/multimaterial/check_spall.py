#!/usr/bin/python3
"""Checks make spall's coarse level (h = 0.5 mm, 15 us; tests/multimaterial/spall_coarse.sh).

usage: check_spall.py POST_DIR
Bounds from the levels measured with correction = "budget_momentum", its default band
(correction_band = "inside"), the interface power from both sides and the bounded
Mie-Gruneisen expansion (pipelines/spall/README.md): crater depth 4.886 / 5.165 / 5.821 mm at
h = 0.5 / 0.333 / 0.2 mm, radius 3.519 / 4.218 / 4.644 mm, rear bulge 0.430 / 0.468 / 0.547 mm;
each grows with resolution, by up to 0.66 mm (depth), 0.70 mm (radius) and 0.079 mm (bulge)
per level, so the coarse value must lie between its measured value less one such step and the
value at 0.2 mm. Conservation at this level: mass 2e-12 % at the end (largest 2e-12 %),
energy -1e-12 % (largest 2.8 %), axial momentum 2e-13 % (largest 0.39 %); the issue's criterion
is 0.1 % of mass.
"""
import csv
import json
import math
import os
import sys

from bounds import check_bounds, check_conservation

BOUNDS = {
    "crater_depth_mm": (4.886 - 0.66, 5.821),
    "crater_radius_mm": (3.519 - 0.70, 4.644),
    "rear_bulge_mm": (0.430 - 0.079, 0.547),
}


def main():
    post = sys.argv[1]
    with open(os.path.join(post, "summary.json")) as f:
        s = json.load(f)
    fails = []
    lv = s["levels"][-1]
    m = lv["metrics"]
    if abs(m["end_time_s"] - 15e-6) > 1e-12:
        fails.append("the run ended at %g s, not 15 us" % m["end_time_s"])
    check_bounds(m, BOUNDS, fails)
    c = m["conservation"]
    check_conservation(c, {"mass_pct": 0.1, "mass_pct_max_abs": 0.5, "energy_pct": 0.1, "energy_pct_max_abs": 5.0,
                           "momentum_z_pct": 1e-6, "momentum_z_pct_max_abs": 1.0}, fails)
    with open(os.path.join(post, "table4.csv")) as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    if [r["feature"] for r in rows] != list("abcdef"):
        fails.append("table4.csv has features %s" % [r["feature"] for r in rows])
    a = next((r for r in rows if r["feature"] == "a"), None)
    if a and not math.isclose(float(a["crater_mm"]), m["crater_depth_mm"], rel_tol=1e-4):
        fails.append("table4.csv's a (%s) is not the crater depth (%g)" % (a["crater_mm"], m["crater_depth_mm"]))
    for p in ("plate.png", "dimensions.png", "levels.csv"):
        if not os.path.exists(os.path.join(post, p)):
            fails.append("no " + p)
    print("spall coarse: depth %.3f mm, radius %.3f mm, lip %.3f mm, bulge %.3f mm; mass %.2g %%, energy %.2g %% "
          "(along the way %.3g %%, %.3g %%)" % (m["crater_depth_mm"], m["crater_radius_mm"], m["lip_height_mm"],
                                                m["rear_bulge_mm"], c["mass_pct"], c["energy_pct"],
                                                c["mass_pct_max_abs"], c["energy_pct_max_abs"]))
    if fails:
        print("FAIL: " + "; ".join(fails))
        sys.exit(1)


if __name__ == "__main__":
    main()
