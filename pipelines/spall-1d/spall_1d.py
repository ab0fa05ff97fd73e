#!/usr/bin/python3
"""spall-1d plots and table from what crater-post --metrics spall-1d wrote into DIR.

usage: spall_1d.py DIR
Reads DIR/summary.json, DIR/free_surface_<nx>x<ny>.csv and DIR/porosity_<nx>x<ny>.csv of
every level, and the same of the damage-free run in DIR/no-damage/ where it exists; draws
DIR/free_surface.png (the rear free-surface velocity of every level, the damage-free
finest level beside them), DIR/porosity.png (xi along the target at the first failure and
at the end) and prints one line per level.
"""
import csv
import json
import os
import sys


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return {name: [float(r[k]) for r in rows[1:]] for k, name in enumerate(rows[0])}


def tag(level):
    return "%dx%d" % tuple(level["cells"])


def fmt(x, spec):
    return "-" if x is None else spec % x


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    summary = json.load(open(os.path.join(out, "summary.json")))
    levels = summary["levels"]
    ref = summary["reference"]
    nodmg_path = os.path.join(out, "no-damage", "summary.json")
    nodmg = json.load(open(nodmg_path)) if os.path.exists(nodmg_path) else None
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(7, 4))
        for lv in levels:
            fs = read_csv(os.path.join(out, "free_surface_%s.csv" % tag(lv)))
            ax.plot([t * 1e6 for t in fs["t"]], fs["v_free_surface"], lw=1, label="voids, h = %.4g mm" % (lv["h"] * 1e3))
        if nodmg:
            lv = nodmg["levels"][-1]
            fs = read_csv(os.path.join(out, "no-damage", "free_surface_%s.csv" % tag(lv)))
            ax.plot([t * 1e6 for t in fs["t"]], fs["v_free_surface"], "k--", lw=1,
                    label="no damage, h = %.4g mm" % (lv["h"] * 1e3))
        ax.axhline(ref["free_surface_peak_acoustic_m_s"], color="grey", lw=0.6, ls=":")
        ax.set_xlabel("t (us)")
        ax.set_ylabel("rear free-surface velocity (m/s)")
        ax.set_title("spall-1d: %.3g mm flyer at %.0f m/s on %.3g mm" % (
            ref["flyer_thickness_mm"], ref["impact_speed_m_s"], ref["target_thickness_mm"]))
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(out, "free_surface.png"), dpi=110)
        fig2, ax2 = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
        for lv in levels:
            p = read_csv(os.path.join(out, "porosity_%s.csv" % tag(lv)))
            times = sorted(set(p["t"]))
            for ax_, t in zip(ax2, (times[0], times[-1])):
                sel = [k for k, tt in enumerate(p["t"]) if tt == t]
                ax_.semilogy([p["depth_lagrangian"][k] * 1e3 for k in sel], [max(p["xi"][k], 1e-6) for k in sel], lw=1,
                             label="h = %.4g mm, t = %.3g us" % (lv["h"] * 1e3, t * 1e6))
        for ax_ in ax2:
            ax_.axvline(ref["spall_plane_depth_acoustic_mm"], color="k", lw=0.6, ls="--")
            ax_.axvline(ref["release_crossing_depth_mm"], color="r", lw=0.6, ls=":")
            ax_.set_ylabel("porosity xi")
            ax_.legend(fontsize=7)
        ax2[0].set_title("first failure (dashed: acoustic plane, dotted: release crossing)")
        ax2[1].set_title("end")
        ax2[1].set_xlabel("Lagrangian depth from the rear face (mm)")
        fig2.tight_layout()
        fig2.savefig(os.path.join(out, "porosity.png"), dpi=110)
    except Exception as e:  # plots are a convenience
        print("spall_1d.py: plot failed:", e, file=sys.stderr)
    print("spall-1d: acoustic plane %.3f mm, release crossing %.3f mm at %.3f us" % (
        ref["spall_plane_depth_acoustic_mm"], ref["release_crossing_depth_mm"], ref["release_crossing_time_s"] * 1e6))
    plain = {tag(lv): lv for lv in nodmg["levels"]} if nodmg else {}
    for lv in levels:
        m = lv["metrics"]
        extra = ""
        if tag(lv) in plain:  # the damage-free run at the same cells
            extra = ", no damage: peak tension %.3f GPa" % plain[tag(lv)]["metrics"]["peak_tension_sigma_zz_gpa"]
        print("spall-1d %s: spall plane %s mm, first failure %s us, peak xi %s, free surface peak %.1f m/s, "
              "pull-back %.1f m/s, spall strength %.3f GPa, peak tension %.3f GPa%s" % (
                  tag(lv), fmt(m.get("spall_plane_depth_mm"), "%.3f"),
                  fmt(None if m.get("first_failure_time_s") is None else m["first_failure_time_s"] * 1e6, "%.3f"),
                  fmt(m.get("peak_porosity"), "%.3g"), m["free_surface_peak_m_s"], m["pullback_m_s"],
                  m["spall_strength_gpa"], m["peak_tension_sigma_zz_gpa"], extra))
    # The run with crack growth: the scab against the damage-only run's spall plane and the
    # layer behind it (its mean velocity at the end: what a scab cut off there carries).
    cracks_path = os.path.join(out, "cracks", "summary.json")
    if os.path.exists(cracks_path):
        cracks = json.load(open(cracks_path))
        damage = {tag(lv): lv for lv in levels}
        rows = ["tag,h_mm,scab_detached,scab_thickness_mm,scab_extent_mm,scab_velocity_m_s,scab_momentum_kg_m_s,"
                "target_fragments,spall_plane_depth_mm,layer_velocity_at_first_failure_m_s,layer_velocity_behind_spall_plane_m_s,"
                "mass_pct,target_mass_pct,energy_pct,wall_s,interface_tracking_share_pct,crack_share_pct"]
        for lv in cracks["levels"]:
            m = lv["metrics"]
            d = damage.get(tag(lv), {}).get("metrics", {})
            cons = m.get("conservation", {}) if isinstance(m.get("conservation"), dict) else {}
            rows.append(",".join(str(x) for x in (
                tag(lv), lv["h"] * 1e3, m.get("scab_detached"), m.get("scab_thickness_mm"), m.get("scab_extent_mm"),
                m.get("scab_velocity_m_s"), m.get("scab_momentum_kg_m_s"), m.get("target_fragments"),
                d.get("spall_plane_depth_mm"), d.get("layer_velocity_at_first_failure_m_s"),
                d.get("layer_velocity_behind_spall_plane_m_s"), cons.get("mass_pct"),
                cons.get("materials", {}).get("al_target", {}).get("mass_pct"), cons.get("energy_pct"), lv.get("wall_s"),
                lv.get("interface_tracking_share_pct"), lv.get("crack_share_pct"))))
            print("spall-1d cracks %s: scab %s, %s mm thick (damage-only spall plane %s mm), %s m/s (damage-only layer "
                  "behind the plane: %s m/s at the first failure, %s m/s at the end), %s target pieces" % (
                      tag(lv), "detached" if m.get("scab_detached") else "not detached",
                      fmt(m.get("scab_thickness_mm"), "%.3f"), fmt(d.get("spall_plane_depth_mm"), "%.3f"),
                      fmt(m.get("scab_velocity_m_s"), "%.1f"), fmt(d.get("layer_velocity_at_first_failure_m_s"), "%.1f"),
                      fmt(d.get("layer_velocity_behind_spall_plane_m_s"), "%.1f"), fmt(m.get("target_fragments"), "%.0f")))
        with open(os.path.join(out, "scab.csv"), "w") as f:
            f.write("\n".join(rows) + "\n")


if __name__ == "__main__":
    main()
