#!/usr/bin/python3
"""impact-1d plots from what crater-post --metrics impact-1d wrote into DIR.

usage: impact_1d.py DIR
Reads DIR/summary.json (levels, reference.exact), DIR/profile.csv (the finest level at the
plateau time) and DIR/budget.csv (its budget history); draws DIR/impact-1d.png and
DIR/budget.png and prints one line per level.
"""
import csv
import json
import os
import sys


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return {name: [r[k] for r in rows[1:]] for k, name in enumerate(rows[0])}


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    summary = json.load(open(os.path.join(out, "summary.json")))
    levels = summary["levels"]
    exact = summary["reference"]["exact"]
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        prof = read_csv(os.path.join(out, "profile.csv"))
        fig, ax = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
        for mat, colour in zip(dict.fromkeys(prof["material"]), ("b", "r")):
            sel = [k for k, m in enumerate(prof["material"]) if m == mat]
            z = [float(prof["z"][k]) * 1e3 for k in sel]
            ax[0].plot(z, [float(prof["sigma_xx"][k]) / 1e9 for k in sel], colour + "-", label=mat)
            ax[1].plot(z, [float(prof["u"][k]) for k in sel], colour + "-")
        ax[0].axhline(exact["interface_sigma"] / 1e9, color="k", ls="--", lw=0.8, label="exact")
        ax[0].set_ylabel("sigma_zz (GPa)")
        ax[0].legend()
        ax[1].axhline(-exact["interface_velocity"], color="k", ls="--", lw=0.8)
        ax[1].set_ylabel("v (m/s)")
        ax[1].set_xlabel("z (mm)")
        fig.suptitle("impact-1d: flyer at %.0f m/s, t = %.2f us" % (exact["flyer_speed"], levels[-1]["metrics"]["plateau_time_s"] * 1e6))
        fig.savefig(os.path.join(out, "impact-1d.png"), dpi=110)
        b = {k: [float(x) for x in v] for k, v in read_csv(os.path.join(out, "budget.csv")).items()}
        t = [x * 1e6 for x in b["time_s"]]
        fig2, ax2 = plt.subplots(figsize=(7, 3.5))
        # The content columns (the outflow and wall ones start at zero).
        for col in [c for c in b if c.endswith("_mass_kg") and "_outflow_" not in c and "_wall_" not in c]:
            ax2.plot(t, [100 * (v / b[col][0] - 1) for v in b[col]], label=col[:-len("_kg")])
        ax2.plot(t, [100 * (v / b["total_energy_j"][0] - 1) for v in b["total_energy_j"]], label="total energy")
        if "error_energy_pct" in b:  # with what left and what the walls took
            ax2.plot(t, b["error_energy_pct"], "k--", label="energy conservation error")
        ax2.set_xlabel("t (us)")
        ax2.set_ylabel("change (%)")
        ax2.legend()
        fig2.tight_layout()
        fig2.savefig(os.path.join(out, "budget.png"), dpi=110)
    except Exception as e:  # plots are a convenience
        print("impact_1d.py: plot failed:", e, file=sys.stderr)
    for lv in levels:
        m = lv["metrics"]
        print("impact-1d %d x %d: plateau error max %.3f %% (target u %.2f%%, sigma %.2f%%; flyer u %.2f%%, sigma %.2f%%), "
              "separation at %.3g s, mass change max %.2e" % (lv["cells"][0], lv["cells"][1], m["plateau_error_max_pct"],
              m["target_velocity_error_pct"], m["target_sigma_error_pct"], m["flyer_velocity_error_pct"],
              m["flyer_sigma_error_pct"], m["separation_time_s"], m["total_mass_change_max_rel"]))


if __name__ == "__main__":
    main()
