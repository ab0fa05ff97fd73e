#!/usr/bin/python3
"""Checks of the multimaterial coarse runs; bounds from the measured levels (see below)."""
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "../../pipelines/multimaterial"))
import mmio  # noqa: E402
import numpy as np  # noqa: E402

# Bounds, from the measured coarse levels (this machine, build-mm, the commit that added
# them): impact-1d at 240 cells: max plateau error 0.0093 % (0.003 % at 480); separation at
# 3.8 us both levels. Taylor A at 20 x 52 cells: L = 17.92 mm, D = 13.86 mm, mass -1.94 %;
# at 40 x 104: 17.44 mm, 15.29 mm, -0.68 %. The bounds hold the coarse values to about
# +-3 % (length) and +-6 % (footprint), a change of the scheme beyond that must be looked at.
# Free-surface fronts moved with the extrapolated interior velocity (build-mm2): Taylor A
# 20 x 52: L = 17.92 mm, D = 13.85 mm, mass -0.52 % (was -2.14 %); 40 x 104: 17.50 mm,
# 14.46 mm, -0.24 %. The same velocity extrapolated by a parabola through three probes:
# 20 x 52: L = 17.94 mm, D = 13.72 mm, mass -0.185 % (the straight line: -0.52 %, beyond
# the bound below); 40 x 104: 17.51 mm, 14.42 mm, -0.011 %.
PLATEAU_240 = 0.05
TAYLOR_L = (17.4, 18.4)
TAYLOR_D = (13.0, 14.7)
TAYLOR_MASS = 0.3
# Side wall (contact probe, 20 x 52, 5 us): max mass change 0.0007 % (tube lifted 2 mm off
# the bottom wall); with the tube standing on the bottom wall 0.0015 % with the side wall's
# markers held on it, 2.2 % when they crept off it (half a column of vertices left the tube).
SIDE_WALL_MASS = 0.05
# Friction (contact probe, 40 x 104, 10 us): the tube's largest axial momentum is 0.9 % of
# the rod's at impact without friction and 17.0 % with mu = 0.3 (at 20 x 52 the two are
# 13.7 and 12.1 %: too coarse to tell, hence 40 x 104).
FRICTIONLESS_DRAG = 3.0
FRICTION_DRAG = 10.0

what, path = sys.argv[1], sys.argv[2]
fails = []


def need(ok, msg):
    print(("ok   " if ok else "FAIL ") + msg)
    if not ok:
        fails.append(msg)


if what == "impact_1d":
    m = json.load(open(path))["levels"][0]["metrics"]
    need(m["plateau_error_max_pct"] < PLATEAU_240,
         "plateaus within bound of exact: max error %.4f %%" % m["plateau_error_max_pct"])
    need(m["separated"], "flyer separates after the release returns")
    need(3.0e-6 < m["separation_time_s"] < 4.5e-6, "separation time %.3g s in (3.0, 4.5) us" % m["separation_time_s"])
    need(m["gap_at_end_m"] > 5e-4, "gap at the end %.3g m > 0.5 mm" % m["gap_at_end_m"])
    need(m["total_mass_change_max_rel"] < 2e-3, "mass change max %.2e < 2e-3" % m["total_mass_change_max_rel"])
elif what == "block":
    cps = mmio.checkpoints(path)
    x0, y0, _ = mmio.fronts(cps[0])["block"]
    x1, y1, _ = mmio.fronts(cps[-1])["block"]
    t = float(np.ravel(mmio.header(cps[-1])["time"])[0])
    shift = x1.mean() - x0.mean()
    need(abs(shift - 500.0 * t) < 1e-9, "front translated by v t (%.9g vs %.9g m)" % (shift, 500 * t))
    need(abs(y1.min() - y0.min()) < 1e-12 and abs(y1.max() - y0.max()) < 1e-12, "no motion across the flow")
    b = mmio.budget_series(path)
    need(np.max(np.abs(b[:, 2] / b[0, 2] - 1)) < 2e-3, "mass within 0.2 %% along the way (max %.2e)" % np.max(np.abs(b[:, 2] / b[0, 2] - 1)))
    need(abs(b[-1, 2] / b[0, 2] - 1) < 1e-10, "mass back to round-off at whole-cell shifts (%.2e)" % abs(b[-1, 2] / b[0, 2] - 1))
    need(abs(b[-1, 5] / b[0, 5] - 1) < 1e-10, "energy conserved (%.2e)" % abs(b[-1, 5] / b[0, 5] - 1))
elif what == "taylor":
    m = json.load(open(path))["levels"][0]["metrics"]
    need(m["kinetic_end_pct"] < 1.0, "comes to rest: kinetic energy %.3f %% of initial" % m["kinetic_end_pct"])
    need(TAYLOR_L[0] < m["final_length_mm"] < TAYLOR_L[1],
         "final length %.3f mm" % m["final_length_mm"])
    need(TAYLOR_D[0] < m["footprint_diameter_mm"] < TAYLOR_D[1],
         "footprint diameter %.3f mm" % m["footprint_diameter_mm"])
    need(abs(m["mass_change_end_pct"]) < TAYLOR_MASS,
         "mass change %.3f %%" % m["mass_change_end_pct"])
elif what == "side_wall":
    cps = mmio.checkpoints(path)
    with mmio.h5py.File(cps[-1], "r") as f:
        upper = float(np.ravel(f["grid"].attrs["upper"])[0])
        h = float(np.ravel(f["grid"].attrs["spacing"])[0])
    x0, _, _ = mmio.fronts(cps[0])["tube"]
    x1, _, _ = mmio.fronts(cps[-1])["tube"]
    on0, near1 = np.sum(x0 == upper), np.sum(x1 > upper - 0.01 * h)
    need(on0 > 0 and np.all(x1[x1 > upper - 0.01 * h] == upper),
         "the tube's markers on the wall stay on it (%d at the start, %d near it at the end)" % (on0, near1))
    b = mmio.budget_series(path)
    dm = 100 * np.max(np.abs(b[:, -5] / b[0, -5] - 1))
    need(dm < SIDE_WALL_MASS, "total mass within %.2f %% (max %.4f %%)" % (SIDE_WALL_MASS, dm))
elif what == "friction":
    def drag(run):
        b = mmio.budget_series(run)
        ix = {c: i for i, c in enumerate(mmio.budget_columns(mmio.checkpoints(run)[0]))}
        return 100 * np.max(np.abs(b[:, ix["tubecu_momentum_y"]])) / abs(b[0, ix["cu_momentum_y"]])
    d0, d1 = drag(path), drag(sys.argv[3])
    need(d0 < FRICTIONLESS_DRAG, "frictionless: the tube takes %.2f %% of the rod's momentum (< %g)" % (d0, FRICTIONLESS_DRAG))
    need(d1 > FRICTION_DRAG, "mu = 0.3: the rod drags the tube, %.2f %% of its momentum (> %g)" % (d1, FRICTION_DRAG))
else:
    sys.exit("unknown check " + what)
sys.exit(1 if fails else 0)
