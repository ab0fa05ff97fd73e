#!/usr/bin/python3
"""Checks of crack-2d's coarse level (tests/multimaterial/crack_2d.sh): at least one crack,
the longest one's centreline not straight, the mass error bounded.

usage: check_crack_2d.py SUMMARY   (the summary.json of pipelines/crack-2d/crack_2d.py)
Bounds from the measured runs (10 cells per mm, the commit that added them): this test's
run (3 us, checkpoints every 0.5 us), make crack-2d's (every 0.25 us) and one to 2.5 us;
the checkpoint instants change the steps, and with them the crack's details.
"""
import json
import sys

# The longest crack's centreline (pipelines/crack-2d/crack_2d.py bend()) departs from its
# chord by 1.20 cells here (4.71 mm chord; 1.19 cells at 2.5 us, 2.3 cells in make
# crack-2d): a spall crack under the flyer's middle that dips by a cell where the edge
# release comes in (x = 1.1-1.6 mm) and rises to its end at 2.4 mm. Half the smallest
# measured bend must remain.
MIN_BEND_CELLS = 0.6
# Mass error (metrics.conservation.mass_pct) at the end: -0.102 % here, -0.144 % in make
# crack-2d, -0.251 % at 2.5 us (before the merge guard of crack_loops.cpp); the largest over
# the run 0.513 %, 0.600 %, 0.513 %. Without cracks the same run ends at -0.019 % (largest
# 0.048 %); at 20 cells per mm +1.9 % (+12.2 % before the merge guard,
# pipelines/crack-2d/README.md). Bounds: twice the largest measured.
MAX_MASS_PCT = 0.5
MAX_MASS_PCT_MAX_ABS = 1.2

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
