#!/usr/bin/python3
"""Checks the spall scene's perforated variant (a 3 mm plate, h = 0.5 mm, 15 us;
tests/multimaterial/spall_perforated.sh).

usage: check_spall_perforated.py POST_DIR
Measured (pipelines/spall/README.md): the plate is perforated at h = 0.5 / 0.333 / 0.2 mm, its
hole's narrowest radius 3.364 / 3.754 / 4.284 mm, growing with resolution by up to 0.53 mm per
level, so the coarse value must lie between its measured value less one such step and the value
at 0.2 mm. A perforated plate has no crater floor: the depth, the floor on the axis and the rear
bulge are not defined (null in summary.json); the plate's mass is kept to 1e-12 % (the glass,
flattened to a sheet that leaves by the grid's bottom, loses 3-4.5 % of its mass in the last
steps of its exit: the total's -0.013 % is reported, not a bound here). The energy
error at this level is -0.84 % at the end (5.6 % along the way; -11 % before the correction
could act on a body that has only vertices near an open side): bounded at 2 % at the end.
"""
import json
import os
import sys

from bounds import check_bounds

BOUNDS = {"hole_radius_mm": (3.364 - 0.53, 4.284)}


def main():
    with open(os.path.join(sys.argv[1], "summary.json")) as f:
        m = json.load(f)["levels"][-1]["metrics"]
    fails = []
    if m.get("perforated") is not True:
        fails.append("perforated is %s, not true" % m.get("perforated"))
    check_bounds(m, BOUNDS, fails)
    for k in ("crater_depth_mm", "crater_floor_axis_mm", "rear_bulge_mm"):
        if m.get(k) is not None:
            fails.append("%s is %s for a perforated plate, not null" % (k, m.get(k)))
    energy = m["conservation"]["energy_pct"]
    if not abs(energy) < 2.0:
        fails.append("energy error %g %% at the end (measured -0.84 %%)" % energy)
    plate = m["conservation"]["materials"]["plate"]["mass_pct"]
    if not abs(plate) < 1e-6:
        fails.append("the plate's mass error %g %% (measured 2e-12 %%)" % plate)
    print("spall perforated: hole radius %.3f mm (struck face %.3f, rear face %.3f), plate mass %.2g %%, total "
          "mass %.2g %%, energy %.2g %%" % (m["hole_radius_mm"], m["hole_radius_struck_face_mm"],
                                         m["hole_radius_rear_face_mm"], plate, m["conservation"]["mass_pct"],
                                         m["conservation"]["energy_pct"]))
    if fails:
        print("FAIL: " + "; ".join(fails))
        sys.exit(1)


main()
