#!/usr/bin/python3
"""Taylor impact: final length, footprint diameter, deformed outline, budgets, per level.

usage: taylor.py --out DIR --case NAME [--L0 m --D0 m --V m/s] RUN_DIR [RUN_DIR ...]
Metrics per level (final checkpoint): final_length_mm (highest marker), footprint_diameter_mm
(twice the largest radius of the markers on the wall, z < h/2), kinetic energy left
(kinetic_end_pct of the initial), mass and energy budget changes (per-step rows), wall
time. Writes DIR/summary.json, DIR/outline_<level>.csv (r_mm, z_mm), DIR/outline.png,
DIR/budget.csv and DIR/budget.png (finest level).
"""
import argparse
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mmio  # noqa: E402

# Experiments. Values as quoted in the secondary literature; the primary figures (Johnson &
# Cook 1983, Wilkins & Guinan 1973) were not available to check them: see the report.
EXPERIMENTS = {
    "A": {"source": "Johnson & Cook (1983), 7th Int. Symp. Ballistics, OFHC copper, 190 m/s; "
                    "values as commonly quoted (not checked against the primary figure)",
          "final_length_mm": 16.2, "footprint_diameter_mm": 13.5},
    "B": {"source": "Wilkins & Guinan (1973), J. Appl. Phys. 44, 1200, copper, 210 m/s; "
                    "final dimensions not available here (to be read off their figure)",
          "final_length_mm": None, "footprint_diameter_mm": None},
}




def level(run):
    import h5py
    cps = mmio.checkpoints(run)
    last = cps[-1]
    with h5py.File(last, "r") as f:
        cells = [int(c) for c in np.ravel(f["grid"].attrs["cells"])]
        h = float(np.ravel(f["grid"].attrs["spacing"])[0])
    fr = mmio.fronts(last)
    x, y, _ = list(fr.values())[0]
    on_wall = y < 0.5 * h
    m = {"final_length_mm": float(y.max() * 1e3),
         "footprint_diameter_mm": float(2e3 * x[on_wall].max()) if on_wall.any() else float("nan"),
         "end_time_s": float(np.ravel(mmio.header(last)["time"])[0]), "markers": int(len(x))}
    b = mmio.budget_series(run)
    cols = mmio.budget_columns(cps[0])
    ix = {c: i for i, c in enumerate(cols)}
    mass = b[:, ix["total_mass"]]
    m["mass_change_end_pct"] = float(100 * (mass[-1] / mass[0] - 1))
    m["mass_change_max_pct"] = float(100 * np.max(np.abs(mass / mass[0] - 1)))
    m["energy_change_end_pct"] = float(100 * (b[-1, ix["total_energy"]] / b[0, ix["total_energy"]] - 1))
    ke = b[:, ix["total_kinetic"]]
    m["kinetic_end_pct"] = float(100 * ke[-1] / ke[0])
    below = np.nonzero(ke < 0.01 * ke[0])[0]
    m["rest_time_s"] = float(b[below[0], 0]) if len(below) else -1.0
    m["axial_momentum_end_pct"] = float(100 * b[-1, ix["total_momentum_y"]] / b[0, ix["total_momentum_y"]])
    m["budget_rows"] = int(len(b))
    steps, wall = mmio.solve_log(run)
    lv = {"cells": cells, "h": h, "steps": steps, "wall_s": wall,
          "cell_updates_per_s": steps * cells[0] * cells[1] / wall if wall > 0 else 0.0, "metrics": m}
    return lv, (x, y), b, cols


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", required=True)
    ap.add_argument("--case", default="A")
    ap.add_argument("--L0", type=float, default=25.4e-3)
    ap.add_argument("--D0", type=float, default=7.62e-3)
    ap.add_argument("--V", type=float, default=190.0)
    ap.add_argument("runs", nargs="+")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    res = sorted((level(r) for r in a.runs), key=lambda t: t[0]["cells"][0])
    levels = [r[0] for r in res]
    ex = EXPERIMENTS.get(a.case, {})
    for lv in levels:
        for q in ("final_length_mm", "footprint_diameter_mm"):
            if ex.get(q):
                lv["metrics"][q + "_error_pct"] = 100 * (lv["metrics"][q] - ex[q]) / ex[q]
    for lv, (x, y), _, _ in res:
        np.savetxt(os.path.join(a.out, "outline_%dx%d.csv" % tuple(lv["cells"])), np.c_[x * 1e3, y * 1e3],
                   delimiter=",", header="r_mm,z_mm", comments="", fmt="%.6f")
    # Convergence: differences between successive levels, and the observed order from the
    # finest three levels in a constant ratio of h (e.g. 40, 80, 160 cells), where the two
    # differences have the same sign.
    conv = {}
    hs = [lv["h"] for lv in levels]
    triples = [(i, j, k) for i in range(len(hs)) for j in range(i + 1, len(hs)) for k in range(j + 1, len(hs))
               if abs(hs[i] / hs[j] - hs[j] / hs[k]) < 1e-9 * hs[i] / hs[j]]
    for q in ("final_length_mm", "footprint_diameter_mm", "mass_change_end_pct", "energy_change_end_pct"):
        v = [lv["metrics"][q] for lv in levels]
        conv[q] = {"values": v, "successive_differences": list(np.diff(v))}
        if triples:
            i, j, k = triples[-1]
            conv[q]["order_levels"] = [levels[i]["cells"], levels[j]["cells"], levels[k]["cells"]]
            d1, d2 = v[j] - v[i], v[k] - v[j]
            # An order only where the differences shrink monotonically; growing differences
            # (not yet in the asymptotic range) are flagged instead.
            contracting = d2 != 0 and d1 * d2 > 0 and abs(d2) < abs(d1)
            conv[q]["observed_order"] = float(np.log(abs(d1 / d2)) / np.log(hs[i] / hs[j])) if contracting else None
            conv[q]["differences_grow"] = bool(abs(d2) >= abs(d1))
    summary = {"case": "taylor", "taylor_case": a.case, "initial": {"length_mm": a.L0 * 1e3, "diameter_mm": a.D0 * 1e3,
               "speed_m_per_s": a.V}, "levels": levels, "convergence": conv,
               "reference": {"experiment": ex, "model": "OFHC copper, Johnson-Cook (original log-rate form), Mie-Gruneisen, "
                             "data/materials.toml ofhc_copper; frictionless rigid wall (mirror)"}}
    json.dump(summary, open(os.path.join(a.out, "summary.json"), "w"), indent=2)
    lv, _, b, cols = res[-1]
    np.savetxt(os.path.join(a.out, "budget.csv"), b, delimiter=",", header=",".join(cols), comments="", fmt="%.12g")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(5, 7))
        R0 = a.D0 / 2 * 1e3
        ax.plot([0, R0, R0, 0], [0, 0, a.L0 * 1e3, a.L0 * 1e3], "k:", label="initial")
        for lv, (x, y), _, _ in res:
            ax.plot(x * 1e3, y * 1e3, "-", label="h = %.3g mm" % (lv["h"] * 1e3))
        if ex.get("final_length_mm"):
            ax.axhline(ex["final_length_mm"], color="gray", lw=0.8, ls="--", label="experiment")
            ax.plot([ex["footprint_diameter_mm"] / 2], [0], "k^")
        ax.set_aspect("equal")
        ax.set_xlabel("r (mm)")
        ax.set_ylabel("z (mm)")
        ax.legend(fontsize=8)
        ax.set_title("Taylor %s: %.0f m/s" % (a.case, a.V))
        fig.tight_layout()
        fig.savefig(os.path.join(a.out, "outline.png"), dpi=110)
        ix = {c: i for i, c in enumerate(cols)}
        fig2, ax2 = plt.subplots(figsize=(7, 3.5))
        t = b[:, 0] * 1e6
        ax2.plot(t, 100 * (b[:, ix["total_mass"]] / b[0, ix["total_mass"]] - 1), label="mass change (%)")
        ax2.plot(t, 100 * (b[:, ix["total_energy"]] / b[0, ix["total_energy"]] - 1), label="energy change (%)")
        ax2.plot(t, 100 * b[:, ix["total_kinetic"]] / b[0, ix["total_kinetic"]], label="kinetic (% of initial)")
        ax2.set_xlabel("t (us)")
        ax2.legend()
        fig2.tight_layout()
        fig2.savefig(os.path.join(a.out, "budget.png"), dpi=110)
    except Exception as e:
        print("taylor.py: plot failed:", e, file=sys.stderr)
    for lv in levels:
        m = lv["metrics"]
        print("taylor %s %d x %d: L = %.3f mm, footprint D = %.3f mm, KE end %.2f %%, mass change %.3f %%, energy change %.2f %%, wall %.1f s"
              % (a.case, lv["cells"][0], lv["cells"][1], m["final_length_mm"], m["footprint_diameter_mm"], m["kinetic_end_pct"],
                 m["mass_change_end_pct"], m["energy_change_end_pct"], lv["wall_s"]))


if __name__ == "__main__":
    main()
