#!/usr/bin/python3
"""make wilkins, free-face part: plots of what crater-post --metrics wilkins-free wrote into
DIR, and the symmetric-piston levels of crater-solids-verify added to its summary.

usage: wilkins_free.py --piston PISTON_SUMMARY.json DIR
Reads DIR/summary.json (levels, reference), DIR/xt.csv (sigma_zz of the finest level at
every checkpoint), DIR/free_surface_<nx>x<ny>.csv (per level), DIR/profile.csv (finest
level at t2); adds "symmetric_piston" to DIR/summary.json; draws DIR/wilkins-xt.png and
DIR/wilkins-free.png; prints one line per level.
"""
import argparse
import csv
import json
import os
import sys


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return {name: [r[k] for r in rows[1:]] for k, name in enumerate(rows[0])}


def floats(col):
    return [float(x) for x in col]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--piston", required=True, help="summary.json of the symmetric-piston levels")
    ap.add_argument("dir")
    a = ap.parse_args()
    path = os.path.join(a.dir, "summary.json")
    summary = json.load(open(path))
    piston = json.load(open(a.piston))
    summary["symmetric_piston"] = {"setup": "crater-solids-verify wilkins: a 400 m/s piston on one plate (no free faces)",
                                   "levels": piston.get("levels", []),
                                   "variants_at_finest_level": piston.get("variants_at_finest_level", [])}
    with open(path, "w") as f:
        json.dump(summary, f, indent=2)
    plot(summary, a.dir)
    for lv in summary["levels"]:
        m = lv["metrics"]
        print("wilkins free faces %d x %d: elastic %.1f m/s (%.2f %%), plastic %.1f m/s (%.2f %%), HEL %.3f GPa "
              "(%.2f %%), plateau max %.2f %%, release at interface %.3f us (exact %.3f), station %.3f us (exact %.3f), "
              "free surface peak %.1f m/s, pull-back %.1f m/s" % (
                  lv["cells"][0], lv["cells"][1], m["elastic_speed_m_per_s"], m["elastic_speed_error_pct"],
                  m["plastic_speed_m_per_s"], m["plastic_speed_error_pct"], m["hel_sigma_zz"] / 1e9,
                  m["hel_error_pct"], m["plateau_error_max_pct"], m["release_at_interface_s"] * 1e6,
                  m["release_at_interface_exact_s"] * 1e6, m["release_at_station_s"] * 1e6,
                  m["release_at_station_exact_s"] * 1e6, m["free_surface_peak_velocity"], m["pull_back_velocity"]))


def plot(summary, out):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        import numpy as np
    except Exception as e:  # plots are a convenience
        print("wilkins_free.py: no matplotlib:", e, file=sys.stderr)
        return
    levels = summary["levels"]
    # x-t diagram of the axial stress (finest level), void left blank.
    xt = read_csv(os.path.join(out, "xt.csv"))
    t, z, sig = np.array(floats(xt["t"])), np.array(floats(xt["z"])), np.array(floats(xt["sigma_zz"]))
    ts, zs = np.unique(t), np.unique(z)
    img = np.full((len(ts), len(zs)), np.nan)
    img[np.searchsorted(ts, t), np.searchsorted(zs, z)] = sig / 1e9
    fig, ax = plt.subplots(1, 2, figsize=(12, 5))
    im = ax[0].pcolormesh(zs * 1e3, ts * 1e6, img, shading="auto", cmap="RdBu_r", vmin=-7, vmax=7)
    fig.colorbar(im, ax=ax[0], label="sigma_zz (GPa, tension +)")
    ax[0].set_xlabel("z (mm)")
    ax[0].set_ylabel("t (us)")
    ax[0].set_title("x-t: axial stress, %d cells along z" % levels[-1]["cells"][1])
    rel = summary["reference"]["release_head"]
    for lv in levels:
        h = read_csv(os.path.join(out, "free_surface_%dx%d.csv" % tuple(lv["cells"])))
        ax[1].plot([x * 1e6 for x in floats(h["t"])], floats(h["v_free_surface"]),
                   label="rear free surface, %d" % lv["cells"][1])
    ax[1].plot([x * 1e6 for x in floats(h["t"])], floats(h["v_interface"]), "k--", lw=0.8, label="interface (target side)")
    ax[1].axvline(rel["release_at_interface_s"] * 1e6, color="gray", ls=":", label="exact release head at interface")
    fa = summary["reference"]["free_surface_acoustic"]
    ax[1].axhline(fa["hel_step"], color="c", ls=":", lw=0.8, label="2 u_HEL")
    ax[1].axhline(fa["peak"], color="m", ls=":", lw=0.8, label="2 u_p")
    ax[1].set_xlabel("t (us)")
    ax[1].set_ylabel("|v| (m/s)")
    ax[1].legend(fontsize=7)
    ax[1].set_title("free-surface velocity (pull-back)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "wilkins-xt.png"), dpi=110)
    plt.close(fig)
    # Profiles at t2 (finest level).
    prof = read_csv(os.path.join(out, "profile.csv"))
    ex = summary["reference"]["exact_two_wave"]
    fig, ax = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    for (mat, c), label in zip(zip(dict.fromkeys(prof["material"]), ("b", "r")), ("target", "flyer")):
        sel = [k for k, m in enumerate(prof["material"]) if m == mat]
        zz = [float(prof["z"][k]) * 1e3 for k in sel]
        ax[0].plot(zz, [float(prof["sigma_xx"][k]) / 1e9 for k in sel], c + "-", label=label)
        ax[1].plot(zz, [-float(prof["u"][k]) for k in sel], c + "-")
    for q in ("middle", "behind"):
        ax[0].axhline(ex[q]["sigma_xx"] / 1e9, color="k", ls="--", lw=0.7)
        ax[1].axhline(ex[q]["u"], color="k", ls="--", lw=0.7)
    ax[0].set_ylabel("sigma_zz (GPa)")
    ax[0].legend()
    ax[1].set_ylabel("|v| (m/s)")
    ax[1].set_xlabel("z (mm)")
    fig.suptitle("Wilkins, free faces: t = %.2f us (dashed: exact two-wave plateaus)" % (levels[-1]["metrics"]["t2_s"] * 1e6))
    fig.savefig(os.path.join(out, "wilkins-free.png"), dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    main()
