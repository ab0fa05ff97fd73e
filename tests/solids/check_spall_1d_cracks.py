#!/usr/bin/python3
"""Checks the coarse spall-1d level with crack growth (tests/solids/spall_1d.sh).

usage: check_spall_1d_cracks.py OUT
OUT holds the damage-only run's summary.json and cracks/summary.json. Bounds from the
measured levels (make spall-1d, 10 to 80 cells per mm, 2 mm on 6 mm at 800 m/s): the scab
thickness was -20.7, -11.3, -1.2, -0.6 % off the damage-only spall plane, its velocity -13,
-9, -6, -3 % off the damage-only layer's at the first failure, the target's mass error
-1.06, +0.54, +1.18, +1.34 % (this test's checkpoint times: -20.7 %, -13 %, -0.92 %); at 10
cells/mm the scab must come off as those figures say, each bound a little beyond the
coarse level's value (a regression guard, not a target).
"""
import json
import sys


def main():
    out = sys.argv[1]
    dmg = json.load(open(out + "/summary.json"))["levels"][0]["metrics"]
    lv = json.load(open(out + "/cracks/summary.json"))["levels"][0]
    m = lv["metrics"]
    errors = []
    if not m.get("scab_detached"):
        errors.append("no scab came off (target pieces: %s)" % m.get("target_fragments"))
    else:
        thick = m["scab_thickness_mm"] / dmg["spall_plane_depth_mm"] - 1
        speed = m["scab_velocity_m_s"] / dmg["layer_velocity_at_first_failure_m_s"] - 1
        mass = m["conservation"]["materials"]["al_target"]["mass_pct"]
        if not -0.23 <= thick <= 0.05:
            errors.append("scab thickness %.3f mm is %.1f %% off the spall plane %.3f mm (measured -20.7 %%)" % (
                m["scab_thickness_mm"], 100 * thick, dmg["spall_plane_depth_mm"]))
        if not -0.18 <= speed <= 0.05:
            errors.append("scab velocity %.1f m/s is %.1f %% off the layer's %.1f m/s (measured -13 %%)" % (
                m["scab_velocity_m_s"], 100 * speed, dmg["layer_velocity_at_first_failure_m_s"]))
        if not abs(mass) <= 1.3:
            errors.append("target mass error %.3f %% beyond 1.3 %% (measured -0.92 %%)" % mass)
    cracks = m.get("cracks", {})
    if not cracks or cracks.get("count", 0) < 1:
        errors.append("metrics.cracks has no crack")
    if not lv.get("crack_share_pct", 0) > 0:
        errors.append("no crack handling time in the run's log")
    if errors:
        sys.exit("FAILED: " + "; ".join(errors))
    print("spall-1d with cracks at the coarse level: scab %.3f mm at %.1f m/s, %d target pieces, mass %.3f %%, "
          "cracks %.2f %% of the run" % (m["scab_thickness_mm"], m["scab_velocity_m_s"], m["target_fragments"],
                                          m["conservation"]["materials"]["al_target"]["mass_pct"], lv["crack_share_pct"]))


if __name__ == "__main__":
    main()
