#!/usr/bin/python3
"""Checks make plugging's coarse level (h = 0.5 mm, 298 m/s, 200 us; tests/multimaterial/
plugging_coarse.sh).

usage: check_plugging.py OUT
Bounds from the levels measured with correction = "budget_momentum", its default band
(correction_band = "inside"), the interface power from both sides and the bounded
Mie-Gruneisen expansion (pipelines/plugging/README.md): residual velocity 134.9 / 178.6 m/s at
h = 0.5 / 0.25 mm, plug 15.33 / 18.14 g at 146.1 / 176.8 m/s, separated by 130 / 110 us
(checkpoints every 10 us; with the paper's expansion 134.9 / 174.0 m/s and 15.33 / 18.68 g).
The test writes checkpoints every 20 us (output times clip steps): 134.7 m/s, 15.50 g,
separated by 140 us. Both grow with resolution, the residual velocity by 43.7 m/s and the plug
by 2.81 g from 0.5 to 0.25 mm (39.0 m/s and 3.35 g with the paper's expansion; the bounds take
the larger steps), so the coarse value must lie between its measured value less one such step and the
finer level's; the plug must have separated within one output interval of the measured 140 us;
the projectile's velocity has settled (crater-post's residual_settled; its range over the
quietest window after the separation is 0.068 m/s with checkpoints every 10 us, 0.094 m/s with
the test's). Conservation at this level: mass +0.016 % at the end (largest 0.021 %), energy
+0.067 % (largest 0.090 %), axial momentum 0; the issue's criterion is 0.1 % of mass.
"""
import csv
import json
import math
import os
import sys

from bounds import check_bounds, check_conservation

BOUNDS = {
    "residual_velocity_m_s": (134.7 - 43.7, 178.6),
    "plug_mass_g": (15.50 - 3.35, 18.14),
}


def main():
    out = sys.argv[1]
    with open(os.path.join(out, "v298", "post", "summary.json")) as f:
        lv = json.load(f)["levels"][-1]
    m = lv["metrics"]
    fails = []
    if m.get("outcome") != "perforated":
        fails.append("outcome %s, not perforated" % m.get("outcome"))
    if not m.get("residual_settled"):
        fails.append("the residual velocity has not settled (range %s m/s)" % m.get("residual_range_m_s"))
    if m.get("projectile_left_grid"):
        fails.append("the projectile left the grid before the end")
    if not (isinstance(m.get("plug_separation_time_us"), (int, float)) and m["plug_separation_time_us"] <= 160):
        fails.append("plug separated at %s us, not by 160 us" % m.get("plug_separation_time_us"))
    check_bounds(m, BOUNDS, fails)
    c = m["conservation"]
    check_conservation(c, {"mass_pct": 0.1, "mass_pct_max_abs": 0.1, "energy_pct": 0.5, "momentum_z_pct": 1e-6}, fails)
    with open(os.path.join(out, "table6.csv")) as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    if len(rows) != 1 or float(rows[0]["vi_m_s"]) != 298.0:
        fails.append("table6.csv has rows %s" % [r.get("vi_m_s") for r in rows])
    elif not math.isclose(float(rows[0]["vr_m_s"]), m["residual_velocity_m_s"], rel_tol=1e-5):
        fails.append("table6.csv's vr (%s) is not the residual velocity (%g)" % (rows[0]["vr_m_s"],
                                                                                 m["residual_velocity_m_s"]))
    elif float(rows[0]["vr_experiment_m_s"]) != 241.4:
        fails.append("table6.csv's experiment at 298 m/s is %s, not 241.4" % rows[0]["vr_experiment_m_s"])
    for p in ("residual.png", "history.png", "sequence.png", "summary.json", "v298/post/projectile_80x238.csv",
              "v298/post/fronts_80x238.csv"):
        if not os.path.exists(os.path.join(out, p)):
            fails.append("no " + p)
    print("plugging coarse: vr %.1f m/s (settled, range %.2g), plug %.2f g at %.1f m/s, separated by %.0f us; "
          "mass %.2g %% (largest %.2g %%), energy %.2g %%" % (
              m["residual_velocity_m_s"], m["residual_range_m_s"], m["plug_mass_g"], m["plug_velocity_m_s"],
              m["plug_separation_time_us"], c["mass_pct"], c["mass_pct_max_abs"], c["energy_pct"]))
    if fails:
        print("FAIL: " + "; ".join(fails))
        sys.exit(1)


if __name__ == "__main__":
    main()
