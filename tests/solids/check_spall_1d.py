#!/usr/bin/python3
"""Checks the coarse spall-1d level (tests/solids/spall_1d.sh).

usage: check_spall_1d.py OUT VOIDS_CKPT NO_DAMAGE_CKPT
Bounds from the measured levels (10 to 160 cells per mm, make spall-1d): the coarse level
must spall, at a depth within 10 % of the flyer thickness of the acoustic plane, at about
the time and with about the pull-back the finer levels converge to; the damage-free run
must not fail and must carry the tension the voids relieve; only the voids' material
carries the porosity xi.
"""
import json
import sys

import h5py


def main():
    out, voids_ckpt, plain_ckpt = sys.argv[1:4]
    s = json.load(open(out + "/summary.json"))
    n = json.load(open(out + "/no-damage/summary.json"))
    m, d, ref = s["levels"][0]["metrics"], n["levels"][0]["metrics"], s["reference"]
    errors = []

    def within(name, v, lo, hi):
        if not (v is not None and lo <= v <= hi):
            errors.append("%s = %s outside [%g, %g]" % (name, v, lo, hi))

    if not m["failed"]:
        errors.append("the target did not fail")
    F = ref["flyer_thickness_mm"]
    # 1.911 mm at this level, 1.79-1.82 mm at 20-160 cells per mm; acoustic plane 2 mm.
    within("spall_plane_depth_mm", m["spall_plane_depth_mm"], 0.9 * F, 1.1 * F)
    # 1.92 us at this level (0.02 us checkpoints), 1.60 us at 160 cells per mm.
    within("first_failure_time_s", m["first_failure_time_s"], 1.5e-6, 2.1e-6)
    within("peak_porosity", m["peak_porosity"], ref["critical_porosity"], 1.1 * ref["critical_porosity"])
    # 793.6 m/s at this level; the acoustic 2 u_p is 800 m/s.
    within("free_surface_peak_m_s", m["free_surface_peak_m_s"], 780.0, 805.0)
    # 167 m/s at this level, 159 m/s at 160 cells per mm (1.19 GPa).
    within("pullback_m_s", m["pullback_m_s"], 140.0, 190.0)
    if not m["spall_signal"]:
        errors.append("no spall signal (the free surface does not accelerate after the pull-back minimum)")
    # The damage-free run: no voids, and the tension the voids relieve (5.45 GPa at every level).
    if d["void_growth"] or "failed" in d:
        errors.append("the damage-free run reports void growth")
    within("no-damage peak_tension_sigma_zz_gpa", d["peak_tension_sigma_zz_gpa"], 5.0, 6.0)
    # 0.39 of the damage-free tension at this level, 0.57 at 80 cells per mm (the growth is
    # rate-limited: the sharper the release, the larger the overshoot above the threshold).
    if not m["peak_tension_sigma_zz_gpa"] < 0.6 * d["peak_tension_sigma_zz_gpa"]:
        errors.append("the voids did not relieve the tension (%.3g vs %.3g GPa)" % (
            m["peak_tension_sigma_zz_gpa"], d["peak_tension_sigma_zz_gpa"]))
    # Model only what is needed: xi only in the material whose voids are on.
    with h5py.File(voids_ckpt, "r") as f:
        if "xi" not in f["fields/materials/al_target"] or "xi" in f["fields/materials/al_flyer"]:
            errors.append("xi must be carried by al_target only")
    with h5py.File(plain_ckpt, "r") as f:
        if any("xi" in f["fields/materials"][mat] for mat in f["fields/materials"]):
            errors.append("the damage-free checkpoint carries xi")
    for e in errors:
        print("check_spall_1d:", e)
    print("check_spall_1d: spall plane %.3f mm, first failure %.2f us, pull-back %.1f m/s, peak tension %.2f GPa "
          "(no damage %.2f GPa)" % (m["spall_plane_depth_mm"], m["first_failure_time_s"] * 1e6, m["pullback_m_s"],
                                     m["peak_tension_sigma_zz_gpa"], d["peak_tension_sigma_zz_gpa"]))
    sys.exit(1 if errors else 0)


if __name__ == "__main__":
    main()
