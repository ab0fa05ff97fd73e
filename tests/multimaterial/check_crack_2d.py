#!/usr/bin/python3
"""Checks of crack-2d's coarse level (tests/multimaterial/crack_2d.sh): at least one crack,
the longest one's centreline not straight, the mass error bounded.

usage: check_crack_2d.py SUMMARY   (the summary.json of pipelines/crack-2d/crack_2d.py; its first level)
Bounds from the measured runs (the commit that added them): this test's run (10 cells per
mm, 3 us, checkpoints every 0.5 us) and make crack-2d's (every 0.25 us; 10 and 20 cells
per mm); the checkpoint instants change the steps, and with them the crack's details.
"""
import json
import sys

# The longest crack's centreline (pipelines/crack-2d/crack_2d.py bend(), the crack and its
# image in the mirror x = 0) departs from its chord by 1.87 cells here (0.19 mm over a
# 4.91 mm chord): the spall crack lies at y = 1.57 mm at the mirror and rises to 1.81 mm
# at its end (x = 2.48 mm), where the release from the flyer's edge comes in. Half the
# measured bend must remain (a straight crack of the same band bins to well under it).
MIN_BEND_CELLS = 0.9
# Mass error (metrics.conservation.mass_pct) at the end: -0.294 % here, -0.234 % in make
# crack-2d (checkpoints every 0.25 us), +0.029 % at 20 cells per mm; the largest over the
# run 0.366 %, 0.308 %, 0.258 %. Without cracks the run ends at -0.019 % (largest
# 0.048 %). Bounds: twice the largest measured. Later, with fragments kept
# (crack_2d_fine.sh, 20 cells per mm to 2.5 us, every 0.5 us): -0.216 % (largest
# 0.426 %); make crack-2d at 20 cells per mm to 3 us: +0.047 % (largest 0.361 %).
MAX_MASS_PCT = 0.6
MAX_MASS_PCT_MAX_ABS = 0.75

fails = []


def need(ok, msg):
    print(("ok   " if ok else "FAIL ") + msg)
    if not ok:
        fails.append(msg)


lv = json.load(open(sys.argv[1]))["levels"][0]
need(lv["crack_count"] >= 1, "cracks: %d (at least 1)" % lv["crack_count"])
if lv["cracks"]:
    c = max(lv["cracks"], key=lambda c: c["length_mm"])
    need(c["bend_cells"] > MIN_BEND_CELLS, "longest crack %s (%.2f mm): centreline bend %.2f cells over a %.2f mm chord "
         "(above %.2f)" % (c["name"], c["length_mm"], c["bend_cells"], c["chord_mm"], MIN_BEND_CELLS))
need(abs(lv["mass_pct"]) < MAX_MASS_PCT, "mass error %.4f %% at the end (|.| below %.2f %%)" % (lv["mass_pct"], MAX_MASS_PCT))
need(lv["mass_pct_max_abs"] < MAX_MASS_PCT_MAX_ABS,
     "largest mass error %.4f %% over the run (below %.2f %%)" % (lv["mass_pct_max_abs"], MAX_MASS_PCT_MAX_ABS))
sys.exit(1 if fails else 0)
