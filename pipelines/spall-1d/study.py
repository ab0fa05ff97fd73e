#!/usr/bin/python3
"""Tabulates the spall-1d study: one row per variant from DIR/<variant>/summary.json.

usage: study.py DIR VARIANT...
Writes DIR/study.csv and DIR/study.md (the variant's flyer, target, speed, xi0, eta and
what crater-post --metrics spall-1d measured at its level) and prints the table and the
threshold speed bracket (the slowest failing and the fastest intact speed of the variants
that differ from the base only by speed).
"""
import json
import os
import sys

COLUMNS = [
    ("variant", None),
    ("flyer_mm", "%.3g"), ("target_mm", "%.3g"), ("speed_m_s", "%.0f"), ("xi0", "%.3g"), ("eta_pa_s", "%.3g"),
    ("failed", "%s"), ("spall_plane_depth_mm", "%.3f"), ("acoustic_mm", "%.3f"), ("crossing_mm", "%.3f"),
    ("minus_acoustic_pct_of_flyer", "%.1f"), ("minus_crossing_pct_of_flyer", "%.1f"), ("first_failure_us", "%.3f"), ("growth_onset_us", "%.3f"),
    ("peak_porosity", "%.3g"), ("free_surface_peak_m_s", "%.1f"), ("spall_signal", "%s"), ("pullback_m_s", "%.1f"),
    ("spall_strength_gpa", "%.3f"), ("peak_tension_gpa", "%.3f"),
]


def value(x, spec):
    if x is None:
        return "-"
    return spec % x if spec else str(x)


def row(out, variant):
    s = json.load(open(os.path.join(out, variant, "summary.json")))
    ref = s["reference"]
    m = s["levels"][-1]["metrics"]
    us = lambda t: None if t is None else t * 1e6
    return {
        "variant": variant,
        "flyer_mm": ref["flyer_thickness_mm"], "target_mm": ref["target_thickness_mm"],
        "speed_m_s": ref["impact_speed_m_s"], "xi0": ref.get("initial_porosity"),
        "eta_pa_s": None, "failed": m.get("failed"), "spall_plane_depth_mm": m.get("spall_plane_depth_mm"),
        "acoustic_mm": ref["spall_plane_depth_acoustic_mm"], "crossing_mm": ref["release_crossing_depth_mm"],
        "minus_acoustic_pct_of_flyer": m.get("spall_plane_minus_acoustic_pct_of_flyer"),
        "minus_crossing_pct_of_flyer": m.get("spall_plane_minus_crossing_pct_of_flyer"),
        "first_failure_us": us(m.get("first_failure_time_s")), "growth_onset_us": us(m.get("growth_onset_time_s")),
        "peak_porosity": m.get("peak_porosity"), "free_surface_peak_m_s": m["free_surface_peak_m_s"],
        "spall_signal": m["spall_signal"], "pullback_m_s": m["pullback_m_s"], "spall_strength_gpa": m["spall_strength_gpa"],
        "peak_tension_gpa": m["peak_tension_sigma_zz_gpa"], "_h": s["levels"][-1]["h"], "_ref": ref,
    }


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    out, variants = sys.argv[1], sys.argv[2:]
    rows = [row(out, v) for v in variants]
    for r in rows:
        r["eta_pa_s"] = r["_ref"].get("viscosity")
    names = [c for c, _ in COLUMNS]
    with open(os.path.join(out, "study.csv"), "w") as f:
        f.write(",".join(names) + "\n")
        for r in rows:
            f.write(",".join("" if r[c] is None else str(r[c]) for c in names) + "\n")
    lines = ["| " + " | ".join(names) + " |", "|" + "---|" * len(names)]
    for r in rows:
        lines.append("| " + " | ".join(value(r[c], spec) for c, spec in COLUMNS) + " |")
    base = next((r for r in rows if r["variant"] == "base"), rows[0])
    speeds = [r for r in rows if (r["variant"] == "base" or r["variant"].startswith("v-"))]
    fail = [r["speed_m_s"] for r in speeds if r["failed"]]
    hold = [r["speed_m_s"] for r in speeds if not r["failed"]]
    lo = max([v for v in hold if not fail or v < min(fail)], default=None)
    hi = min(fail, default=None)
    lines.append("")
    lines.append("h = %.4g mm. Threshold speed (the target reaches the critical porosity): between %s and %s m/s." % (
        base["_h"] * 1e3, value(lo, "%.0f"), value(hi, "%.0f")))
    text = "\n".join(lines) + "\n"
    open(os.path.join(out, "study.md"), "w").write(text)
    print(text, end="")


if __name__ == "__main__":
    main()
