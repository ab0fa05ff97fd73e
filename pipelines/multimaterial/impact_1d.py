#!/usr/bin/python3
"""impact-1d: interface plateaus against the exact impedance match, and the separation.

usage: impact_1d.py --exact EXACT.json --out DIR [--plateau-time T] RUN_DIR [RUN_DIR ...]

For every level (a run folder of crater-solve checkpoints):
  * at the plateau time (the checkpoint nearest to it), the interface position from the
    fronts, then the mean axial velocity and axial stress sigma_zz = -p + s_zz on each side,
    in windows clear of the interface and of the waves (target: 0.3..3 mm below it;
    flyer: 0.3..1.3 mm above it), against the exact interface velocity and stress;
  * the separation: the first time the gap between the flyer's and the target's fronts
    exceeds one cell, and the flyer's and target's mean velocities at the end;
  * the budget (per-step rows of the checkpoints): mass and energy changes per material.
Writes DIR/summary.json, DIR/profile.csv (finest level, plateau time), DIR/impact-1d.png.
"""
import argparse
import json
import os
import sys
import tomllib

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mmio  # noqa: E402


def mg_pressure(mat, rho, e):
    r0 = mat["density"]
    eos = mat["eos"]
    c0, s, g0 = eos["c0"], eos["s"], eos["gamma0"]
    mu = rho / r0 - 1.0
    pc = np.where(mu >= 0, r0 * c0**2 * mu * (1 + (1 - g0 / 2) * mu) / (1 - (s - 1) * mu) ** 2, r0 * c0**2 * mu)
    return pc + g0 * r0 * e


def column(path, scene, mat):
    """Axial profile (first column of nodes) of one material: z, rho, v, p, s_zz, sigma_zz."""
    f = lambda n: mmio.field(path, "materials/%s/%s" % (mat, n))[:, 0]
    rho, rv, E, syy = f("rho"), f("rho_v"), f("E"), f("syy")
    v = rv / rho
    e = (E - 0.5 * rho * v * v) / rho
    p = mg_pressure(scene["materials"][mat], rho, e)
    import h5py
    with h5py.File(path, "r") as hf:
        lo = float(np.ravel(hf["grid"].attrs["lower"])[1])
        dz = float(np.ravel(hf["grid"].attrs["spacing"])[1])
    z = lo + dz * np.arange(len(rho))
    return z, rho, v, p, syy, -p + syy




def level(run, exact, t_plateau):
    cps = mmio.checkpoints(run)
    times = [float(np.ravel(mmio.header(p)["time"])[0]) for p in cps]
    scene = tomllib.loads(mmio.header(cps[0])["scene"].decode() if isinstance(mmio.header(cps[0])["scene"], bytes) else mmio.header(cps[0])["scene"])
    k = int(np.argmin([abs(t - t_plateau) for t in times]))
    p = cps[k]
    fr = mmio.fronts(p)
    zi = 0.5 * (fr["flyer"][1].min() + fr["target"][1].max())
    h = None
    with_grid = scene["grid"]
    ncz = with_grid["cells"][1]
    zt, rt, vt, pt, st, sigt = column(p, scene, "al")
    zf, rf, vf, pf, sf, sigf = column(p, scene, "cu")
    h = zt[1] - zt[0]
    wt = (zt > zi - 3e-3) & (zt < zi - 3e-4)
    wf = (zf > zi + 3e-4) & (zf < zi + 1.3e-3)
    u_ex, s_ex = -exact["interface_velocity"], exact["interface_sigma"]  # flyer moves along -z
    m = {}
    m["plateau_time_s"] = times[k]
    m["interface_z_m"] = zi
    m["target_velocity"] = float(np.mean(vt[wt]))
    m["flyer_velocity"] = float(np.mean(vf[wf]))
    m["target_sigma_zz"] = float(np.mean(sigt[wt]))
    m["flyer_sigma_zz"] = float(np.mean(sigf[wf]))
    m["target_rho"] = float(np.mean(rt[wt]))
    m["flyer_rho"] = float(np.mean(rf[wf]))
    m["target_velocity_error_pct"] = 100 * (m["target_velocity"] - u_ex) / abs(u_ex)
    m["flyer_velocity_error_pct"] = 100 * (m["flyer_velocity"] - u_ex) / abs(u_ex)
    m["target_sigma_error_pct"] = 100 * (m["target_sigma_zz"] - s_ex) / abs(s_ex)
    m["flyer_sigma_error_pct"] = 100 * (m["flyer_sigma_zz"] - s_ex) / abs(s_ex)
    m["target_rho_error_pct"] = 100 * (m["target_rho"] - exact["rho_target"]) / exact["rho_target"]
    m["flyer_rho_error_pct"] = 100 * (m["flyer_rho"] - exact["rho_flyer"]) / exact["rho_flyer"]
    m["plateau_error_max_pct"] = max(abs(m[q]) for q in m if q.endswith("_error_pct"))
    # Separation: the first checkpoint with a gap above one cell.
    t_sep, gap_end = None, 0.0
    for t, c in zip(times, cps):
        f = mmio.fronts(c)
        gap = f["flyer"][1].min() - f["target"][1].max()
        if t_sep is None and gap > h:
            t_sep = t
        gap_end = gap
    m["separation_time_s"] = t_sep if t_sep is not None else -1.0
    m["separated"] = t_sep is not None
    m["gap_at_end_m"] = gap_end
    last = cps[-1]
    fl = mmio.fronts(last)
    _, rf2, vf2, _, _, _ = column(last, scene, "cu")
    _, rt2, vt2, _, _, _ = column(last, scene, "al")
    zz = np.linspace(0, zt[-1], len(vf2))
    inf = (zz > fl["flyer"][1].min() + 2 * h) & (zz < fl["flyer"][1].max() - 2 * h)
    m["flyer_final_mean_velocity"] = float(np.mean(vf2[inf]))
    m["end_time_s"] = times[-1]
    # Budgets.
    b = mmio.budget_series(run)
    cols = mmio.budget_columns(cps[0])
    ix = {c: i for i, c in enumerate(cols)}
    for q in ("al", "cu", "total"):
        m["%s_mass_change_max_rel" % q] = float(np.max(np.abs(b[:, ix[q + "_mass"]] / b[0, ix[q + "_mass"]] - 1)))
        m["%s_mass_change_end_rel" % q] = float(b[-1, ix[q + "_mass"]] / b[0, ix[q + "_mass"]] - 1)
    m["total_energy_change_end_rel"] = float(b[-1, ix["total_energy"]] / b[0, ix["total_energy"]] - 1)
    m["budget_rows"] = int(len(b))
    steps, wall = mmio.solve_log(run)
    cells = [int(with_grid["cells"][0]), int(ncz)]
    lv = {"cells": cells, "h": h, "steps": steps, "wall_s": wall,
          "cell_updates_per_s": steps * cells[0] * cells[1] / wall if wall > 0 else 0.0, "metrics": m}
    prof = (zt, rt, vt, pt, st, sigt, zf, rf, vf, pf, sf, sigf, zi)
    return lv, prof, b, cols


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--exact", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--plateau-time", type=float, default=1.2e-6)
    ap.add_argument("runs", nargs="+")
    a = ap.parse_args()
    exact = json.load(open(a.exact))
    levels, last = [], None
    for r in a.runs:
        lv, prof, b, cols = level(r, exact, a.plateau_time)
        levels.append(lv)
        if last is None or lv["cells"][1] > last[4]:
            last = (prof, b, cols, r, lv["cells"][1])
    levels.sort(key=lambda l: l["cells"][1])
    os.makedirs(a.out, exist_ok=True)
    summary = {"case": "impact-1d", "levels": levels,
               "reference": {"exact": exact, "source": "crater-impact-exact: impedance match of the two-wave "
                             "(elastic precursor + plastic shock) Hugoniots of both perfectly plastic Mie-Gruneisen solids "
                             "(solve/multimaterial/impact_exact.cpp, solve/exact/ep_piston.cpp)",
                             "velocity_sign": "flyer moves along -z: the exact interface velocity is -interface_velocity"}}
    json.dump(summary, open(os.path.join(a.out, "summary.json"), "w"), indent=2)
    # Profile of the finest level: each node from the material present there.
    (zt, rt, vt, pt, st, sigt, zf, rf, vf, pf, sf, sigf, zi), b, cols, _, _ = last
    with open(os.path.join(a.out, "profile.csv"), "w") as f:
        f.write("z,rho,u,p,sxx,sigma_xx,material\n")
        for k in range(len(zt)):
            if zt[k] <= zi:
                f.write("%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,al\n" % (zt[k], rt[k], vt[k], pt[k], st[k], sigt[k]))
            else:
                f.write("%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,cu\n" % (zf[k], rf[k], vf[k], pf[k], sf[k], sigf[k]))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
        sel_t, sel_f = zt <= zi, zf > zi
        ax[0].plot(zt[sel_t] * 1e3, sigt[sel_t] / 1e9, "b-", label="Al target")
        ax[0].plot(zf[sel_f] * 1e3, sigf[sel_f] / 1e9, "r-", label="Cu flyer")
        ax[0].axhline(exact["interface_sigma"] / 1e9, color="k", ls="--", lw=0.8, label="exact")
        ax[0].set_ylabel("sigma_zz (GPa)")
        ax[0].legend()
        ax[1].plot(zt[sel_t] * 1e3, vt[sel_t], "b-")
        ax[1].plot(zf[sel_f] * 1e3, vf[sel_f], "r-")
        ax[1].axhline(-exact["interface_velocity"], color="k", ls="--", lw=0.8)
        ax[1].set_ylabel("v (m/s)")
        ax[1].set_xlabel("z (mm)")
        fig.suptitle("impact-1d: Cu on Al at 500 m/s, t = %.2f us" % (levels[-1]["metrics"]["plateau_time_s"] * 1e6))
        fig.savefig(os.path.join(a.out, "impact-1d.png"), dpi=110)
        fig2, ax2 = plt.subplots(figsize=(7, 3.5))
        ix = {c: i for i, c in enumerate(cols)}
        for q in ("al", "cu", "total"):
            ax2.plot(b[:, 0] * 1e6, (b[:, ix[q + "_mass"]] / b[0, ix[q + "_mass"]] - 1) * 100, label=q + " mass")
        ax2.plot(b[:, 0] * 1e6, (b[:, ix["total_energy"]] / b[0, ix["total_energy"]] - 1) * 100, label="total energy")
        ax2.set_xlabel("t (us)")
        ax2.set_ylabel("change (%)")
        ax2.legend()
        fig2.tight_layout()
        fig2.savefig(os.path.join(a.out, "budget.png"), dpi=110)
    except Exception as e:  # plots are a convenience
        print("impact_1d.py: plot failed:", e, file=sys.stderr)
    # budget.csv of the finest level.
    np.savetxt(os.path.join(a.out, "budget.csv"), b, delimiter=",", header=",".join(cols), comments="", fmt="%.12g")
    for lv in levels:
        m = lv["metrics"]
        print("impact-1d %d x %d: plateau error max %.3f %% (target u %.2f%%, sigma %.2f%%; flyer u %.2f%%, sigma %.2f%%), "
              "separation at %.3g s, mass change max %.2e" % (lv["cells"][0], lv["cells"][1], m["plateau_error_max_pct"],
              m["target_velocity_error_pct"], m["target_sigma_error_pct"], m["flyer_velocity_error_pct"],
              m["flyer_sigma_error_pct"], m["separation_time_s"], m["total_mass_change_max_rel"]))


if __name__ == "__main__":
    main()
