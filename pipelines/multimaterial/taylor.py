#!/usr/bin/python3
"""Taylor impact plots from what crater-post --metrics taylor wrote into DIR.

usage: taylor.py DIR
Reads DIR/summary.json (levels, initial, reference), DIR/outline_<nx>x<ny>.csv (r_mm, z_mm)
and DIR/budget.csv (the finest level's budget history); draws DIR/outline.png and
DIR/budget.png and prints one line per level.
"""
import csv
import json
import os
import sys


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    cols = {name: [float(r[k]) for r in rows[1:]] for k, name in enumerate(rows[0])}
    return cols


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    summary = json.load(open(os.path.join(out, "summary.json")))
    levels = summary["levels"]
    ini = summary["initial"]
    ex = summary.get("reference", {}).get("experiment", {})
    case = summary.get("taylor_case", "")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(5, 7))
        R0, L0 = ini["diameter_mm"] / 2, ini["length_mm"]
        ax.plot([0, R0, R0, 0], [0, 0, L0, L0], "k:", label="initial")
        for lv in levels:
            o = read_csv(os.path.join(out, "outline_%dx%d.csv" % tuple(lv["cells"])))
            ax.plot(o["r_mm"], o["z_mm"], "-", label="h = %.3g mm" % (lv["h"] * 1e3))
        if ex.get("final_length_mm"):
            ax.axhline(ex["final_length_mm"], color="gray", lw=0.8, ls="--", label="experiment")
            ax.plot([ex["footprint_diameter_mm"] / 2], [0], "k^")
        ax.set_aspect("equal")
        ax.set_xlabel("r (mm)")
        ax.set_ylabel("z (mm)")
        ax.legend(fontsize=8)
        ax.set_title("Taylor %s: %.0f m/s" % (case, ini["speed_m_per_s"]))
        fig.tight_layout()
        fig.savefig(os.path.join(out, "outline.png"), dpi=110)
        b = read_csv(os.path.join(out, "budget.csv"))
        t = [x * 1e6 for x in b["time_s"]]
        rel = lambda q: [100 * (v / b[q][0] - 1) for v in b[q]]
        fig2, ax2 = plt.subplots(figsize=(7, 3.5))
        ax2.plot(t, rel("total_mass_kg"), label="mass change (%)")
        ax2.plot(t, rel("total_energy_j"), label="energy change (%)")
        ax2.plot(t, [100 * v / b["total_kinetic_j"][0] for v in b["total_kinetic_j"]], label="kinetic (% of initial)")
        ax2.set_xlabel("t (us)")
        ax2.legend()
        fig2.tight_layout()
        fig2.savefig(os.path.join(out, "budget.png"), dpi=110)
    except Exception as e:  # plots are a convenience
        print("taylor.py: plot failed:", e, file=sys.stderr)
    for lv in levels:
        m = {k: float("nan") if v is None else v for k, v in lv["metrics"].items()}  # null: no footprint
        print("taylor %s %d x %d: L = %.3f mm, footprint D = %.3f mm, KE end %.2f %%, mass change %.3f %%, energy change %.2f %%, wall %.1f s"
              % (case, lv["cells"][0], lv["cells"][1], m["final_length_mm"], m["footprint_diameter_mm"], m["kinetic_end_pct"],
                 m["mass_change_end_pct"], m["energy_change_end_pct"], lv["wall_s"]))


if __name__ == "__main__":
    main()
