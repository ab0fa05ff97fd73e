#!/usr/bin/python3
"""The block on the wall (wall_block.toml): the wall takes the block's x momentum, and the
budget's wall columns account for it: crater-post's metrics.conservation.momentum_x_pct
(content + outflow + wall - initial, of the largest momentum held) stays small, while the
same without the wall columns is most of the momentum. Bounds from the measured run (40 x 20,
12 us): momentum_x error at most 2.67 % over the run (without the wall: 85.5 % at the end),
mass 0.165 %; the wall's mass term (the normal velocity on the wall) 0.06 % of the mass.
budget.csv's error columns end at the summary's figures.
  check_walls.py POST_DIR"""
import csv
import json
import os
import sys

MOMENTUM_MAX_PCT = 4.0   # measured 2.67
MASS_MAX_PCT = 0.3       # measured 0.165
WALL_MASS_MAX = 2e-3     # measured 6.3e-4 of the mass
post = sys.argv[1]
c = json.load(open(os.path.join(post, "summary.json")))["levels"][0]["metrics"]["conservation"]
rows = list(csv.DictReader(open(os.path.join(post, "budget.csv"))))
fails = []


def need(ok, msg):
    print(("ok   " if ok else "FAIL ") + msg)
    if not ok:
        fails.append(msg)


first, last = rows[0], rows[-1]
p0 = float(first["total_momentum_x_kg_m_s"])
p1, wall = float(last["total_momentum_x_kg_m_s"]), float(last["total_wall_momentum_x_kg_m_s"])
without = 100 * (p1 - p0) / abs(p0)
need(c["walls_counted"] is True, "the log has the wall columns")
need(abs(c["momentum_x_pct_max_abs"]) < MOMENTUM_MAX_PCT,
     "x momentum error with the wall: %.3f %% at the end, largest %.3f %% (bound %g)"
     % (c["momentum_x_pct"], c["momentum_x_pct_max_abs"], MOMENTUM_MAX_PCT))
need(abs(without) > 50, "without the wall columns the error would be %.1f %%" % without)
need(abs(wall / p0) > 0.5, "the wall took %.3g of the block's %.3g kg m/s" % (wall, p0))
need(abs(c["mass_pct_max_abs"]) < MASS_MAX_PCT, "mass error %.3f %% largest (bound %g)"
     % (c["mass_pct_max_abs"], MASS_MAX_PCT))
wm = float(last["total_wall_mass_kg"]) / float(first["total_mass_kg"])
need(abs(wm) < WALL_MASS_MAX, "mass through the wall %.2e of the mass (bound %g)" % (wm, WALL_MASS_MAX))
for k in ("mass_pct", "energy_pct", "momentum_x_pct", "momentum_z_pct"):
    need(abs(float(last["error_" + k]) - c[k]) <= 1e-6 * max(1.0, abs(c[k])),
         "budget.csv error_%s ends at the summary's %.6g" % (k, c[k]))
sys.exit(1 if fails else 0)
