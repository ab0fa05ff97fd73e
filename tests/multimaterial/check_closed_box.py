#!/usr/bin/python3
"""Copper filling a box of walls, moving at 200 m/s into one of them (wall_block.toml with
the block over the whole grid and every side a wall: no interface, no open side): the
scheme keeps mass and energy to round-off, so their conservation errors must be round-off
too (measured 1.1e-12 % and 9.7e-13 %), and the walls take no mass or energy (measured
1e-20 kg of 1.79 kg). The x momentum goes to the walls; its error (measured 2.08 % at the
first step, 1.25 % at 12 us) comes from the impulsive start: the first step stops the
half-cell strips on the walls (4.48 kg m/s each), of which the trapezoid of the wall
traction counts a part.
  check_closed_box.py POST_DIR"""
import csv
import json
import os
import sys

ROUND_OFF_PCT = 1e-9
MOMENTUM_MAX_PCT = 2.5   # measured 2.08
post = sys.argv[1]
c = json.load(open(os.path.join(post, "summary.json")))["levels"][0]["metrics"]["conservation"]
last = list(csv.DictReader(open(os.path.join(post, "budget.csv"))))[-1]
fails = []


def need(ok, msg):
    print(("ok   " if ok else "FAIL ") + msg)
    if not ok:
        fails.append(msg)


need(c["mass_pct_max_abs"] < ROUND_OFF_PCT, "mass error %.3g %% largest" % c["mass_pct_max_abs"])
need(c["energy_pct_max_abs"] < ROUND_OFF_PCT, "energy error %.3g %% largest" % c["energy_pct_max_abs"])
wm = abs(float(last["total_wall_mass_kg"]) / float(last["total_mass_kg"]))
we = abs(float(last["total_wall_energy_j"]) / float(last["total_energy_j"]))
need(wm < 1e-12 and we < 1e-12, "mass and energy through the walls: %.2g and %.2g of the content" % (wm, we))
need(c["momentum_x_pct_max_abs"] < MOMENTUM_MAX_PCT, "x momentum error %.3f %% at the end, %.3f %% largest (bound %g)"
     % (c["momentum_x_pct"], c["momentum_x_pct_max_abs"], MOMENTUM_MAX_PCT))
sys.exit(1 if fails else 0)
