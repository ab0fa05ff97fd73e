#!/usr/bin/python3
"""Checks of the multimaterial coarse runs; bounds from the measured levels (see below).
Budgets come from crater-post (budget.csv, summary.json), fronts from the checkpoints."""
import csv
import json
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import checkpoints as ck  # noqa: E402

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

# Labels (two_bodies.toml, t = 0): every material's mass from crater-post against its body's
# rho * volume. Measured (the smoothed Heaviside of the budgets, second order in h): at
# 40 x 80 steel +0.30 %, arne +1.27 % (at 20 x 40: +1.19 %, +5.03 %). The two masses
# differ by a factor of 10.6, so swapped labels miss by about 90 %.
LABEL_MASS = 0.02

what, path = sys.argv[1], sys.argv[2]
fails = []


def budget(post_dir):
    """crater-post's budget.csv as columns by name."""
    with open(os.path.join(post_dir, "budget.csv")) as f:
        rows = list(csv.reader(f))
    return {name: np.array([float(r[k]) for r in rows[1:]]) for k, name in enumerate(rows[0])}, rows[0]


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
    cps = ck.checkpoints(os.path.join(path, "run"))
    x0, y0 = ck.fronts(cps[0])["block"]
    x1, y1 = ck.fronts(cps[-1])["block"]
    t = ck.time(cps[-1])
    shift = x1.mean() - x0.mean()
    need(abs(shift - 500.0 * t) < 1e-9, "front translated by v t (%.9g vs %.9g m)" % (shift, 500 * t))
    need(abs(y1.min() - y0.min()) < 1e-12 and abs(y1.max() - y0.max()) < 1e-12, "no motion across the flow")
    b, _ = budget(os.path.join(path, "post"))
    m, e = b["total_mass_kg"], b["total_energy_j"]
    need(np.max(np.abs(m / m[0] - 1)) < 2e-3, "mass within 0.2 %% along the way (max %.2e)" % np.max(np.abs(m / m[0] - 1)))
    need(abs(m[-1] / m[0] - 1) < 1e-10, "mass back to round-off at whole-cell shifts (%.2e)" % abs(m[-1] / m[0] - 1))
    need(abs(e[-1] / e[0] - 1) < 1e-10, "energy conserved (%.2e)" % abs(e[-1] / e[0] - 1))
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
    cps = ck.checkpoints(os.path.join(path, "run"))
    g = ck.grid(cps[-1])
    upper, h = float(g["upper"][0]), float(g["spacing"][0])
    x0, _ = ck.fronts(cps[0])["tube"]
    x1, _ = ck.fronts(cps[-1])["tube"]
    on0, near1 = np.sum(x0 == upper), np.sum(x1 > upper - 0.01 * h)
    need(on0 > 0 and np.all(x1[x1 > upper - 0.01 * h] == upper),
         "the tube's markers on the wall stay on it (%d at the start, %d near it at the end)" % (on0, near1))
    b, _ = budget(os.path.join(path, "post"))
    dm = 100 * np.max(np.abs(b["total_mass_kg"] / b["total_mass_kg"][0] - 1))
    need(dm < SIDE_WALL_MASS, "total mass within %.2f %% (max %.4f %%)" % (SIDE_WALL_MASS, dm))
elif what == "friction":
    def drag(post):
        b, _ = budget(post)
        return 100 * np.max(np.abs(b["tubecu_momentum_z_kg_m_s"])) / abs(b["cu_momentum_z_kg_m_s"][0])
    d0, d1 = drag(path), drag(sys.argv[3])
    need(d0 < FRICTIONLESS_DRAG, "frictionless: the tube takes %.2f %% of the rod's momentum (< %g)" % (d0, FRICTIONLESS_DRAG))
    need(d1 > FRICTION_DRAG, "mu = 0.3: the rod drags the tube, %.2f %% of its momentum (> %g)" % (d1, FRICTION_DRAG))
elif what == "correction":
    def drift(post):
        b, _ = budget(post)  # content columns: the correction holds content + held back
        m, e = b["total_mass_kg"], b["total_energy_j"]
        return np.max(np.abs(m / m[0] - 1)), np.max(np.abs(e / e[0] - 1))
    m0, e0 = drift(path)
    for name, post in (("frictionless", sys.argv[3]), ("mu = 0.3", sys.argv[4])):
        m1, e1 = drift(post)
        # Measured at 20 x 52: mass 1.7e-6 / 1.8e-6, energy 3.0e-3 / 1.9e-3 (what the
        # internal-energy floor holds back at this coarse level; at 40 x 104 for 10 us the
        # held-back energy is 2e-19 J and the drift 0.0000 %), against 1.72 % without.
        need(m1 < 1e-5 and e1 < 5e-3, "%s with the correction: mass %.1e, energy %.1e along the way" % (name, m1, e1))
    need(e0 > 1e-2, "without it the energy drifts: %.2f %%" % (100 * e0))
elif what == "labels":
    # The bodies of two_bodies.toml: a plate r < 8 mm, 2 < z < 6 mm of steel (7850 kg/m3),
    # listed first, and a cylinder r < 2 mm, 9 < z < 15 mm of "arne" (7800 kg/m3).
    exact = {"steel": 7850.0 * math.pi * 8e-3**2 * 4e-3, "arne": 7800.0 * math.pi * 2e-3**2 * 6e-3}
    lv = json.load(open(os.path.join(path, "summary.json")))["levels"][0]["metrics"]
    mats = lv["materials"]
    need(list(mats) == ["steel", "arne"], "summary lists the materials in the model's order: %s" % list(mats))
    need("axisymmetric" in lv["materials_geometry"], "geometry named: %s" % lv["materials_geometry"])
    b, cols = budget(path)
    need(cols[2] == "steel_mass_kg" and cols[7] == "arne_mass_kg", "budget.csv columns in the model's order: %s" % cols[2:12:5])
    for name, m_exact in exact.items():
        m0 = mats[name]["initial"]["mass_kg"]
        need(abs(m0 / m_exact - 1) < LABEL_MASS,
             "%s: initial mass %.6g kg against rho V = %.6g kg (%.3f %%)" % (name, m0, m_exact, 100 * (m0 / m_exact - 1)))
        # summary.json holds 10 significant digits.
        need(abs(b[name + "_mass_kg"][0] / m0 - 1) < 1e-9, "%s: budget.csv starts at the summary's initial mass" % name)
    p0 = mats["arne"]["initial"]["momentum_z_kg_m_s"]
    need(abs(p0 / (-100.0 * mats["arne"]["initial"]["mass_kg"]) - 1) < 1e-9 and mats["steel"]["initial"]["momentum_z_kg_m_s"] == 0,
         "the moving body's momentum is arne's: %.6g kg m/s" % p0)
    total = lv["materials_total"]["initial"]["mass_kg"]
    need(abs(total / (mats["steel"]["initial"]["mass_kg"] + mats["arne"]["initial"]["mass_kg"]) - 1) < 1e-9,
         "the total is the sum of the materials")
else:
    sys.exit("unknown check " + what)
sys.exit(1 if fails else 0)
