#!/usr/bin/python3
"""make plugging's and make plugging-mesh's tables and pictures from what crater-post wrote.

usage: plugging.py table DIR PAPER_TABLE6_CSV RUN [RUN ...]
       plugging.py mesh DIR PAPER_TABLE6_CSV
table: reads DIR/RUN/post/summary.json (one level each: metrics of
postprocess/metrics/plugging.hpp, conservation, wall time) and the projectile's history
DIR/RUN/post/projectile_<nx>x<ny>.csv; writes
  DIR/table6.csv     per impact speed: the residual velocity of the experiment (Borvik et
                     al., as the paper's table 6 gives it), ours, the paper's, our error
                     against the experiment, the plug, the outcome, the conservation errors
                     and the cost
  DIR/summary.json   the same rows, and the Recht-Ipson fits vr = a (vi^p - vbl^p)^(1/p) of
                     ours and of the experiment (vbl: the ballistic limit)
  DIR/residual.png   residual against impact velocity, with the fits
  DIR/history.png    the projectile's velocity against time per impact speed
  DIR/sequence.png   the perforation at the highest speed: the bodies and their cracks at
                     six checkpoints (the fronts crater-post wrote, RUN/post/fronts_*.csv)
mesh: reads DIR/summary.json (the levels of one speed); writes DIR/mesh.csv (per level:
cell size, cells, wall time, cell updates/s, residual velocity, plug, kinetic-energy loss,
dish, conservation errors) and DIR/mesh.png (the residual velocity and the plug against
cell size and wall time, the experiment's residual velocity where table 6 has the speed) and
DIR/sequence.png and DIR/cracks.png (the shear band's cracks where the plug separates) at
the finest level.
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def num(v):
    return float(v) if isinstance(v, (int, float)) and not isinstance(v, bool) else math.nan


def read_paper(path):
    rows = {}
    with open(path) as f:
        for r in csv.DictReader(line for line in f if not line.startswith("#")):
            rows[float(r["vi"])] = (float(r["vr_experiment"]), float(r["vr_paper"]))
    return rows


def recht_ipson(vi, vr):
    """Least-squares fit of vr = a (vi^p - vbl^p)^(1/p) (0 below vbl) to (vi, vr): a grid
    over p (1.5 to 4) and vbl (0 up to the lowest speed that perforated), a in closed form.
    Returns (a, p, vbl, rms, number of perforating points) or None without two of them."""
    pts = [(x, y) for x, y in zip(vi, vr) if math.isfinite(x) and math.isfinite(y)]
    perforating = [x for x, y in pts if y > 0]
    if len(perforating) < 2:
        return None
    top = min(perforating)
    best = None
    for ip in range(0, 251):
        p = 1.5 + 0.01 * ip
        for ib in range(0, 1001):
            vbl = top * ib / 1000.0
            g = [(x ** p - vbl ** p) ** (1.0 / p) if x > vbl else 0.0 for x, _ in pts]
            gg = sum(v * v for v in g)
            if gg <= 0:
                continue
            a = sum(v * y for v, (_, y) in zip(g, pts)) / gg
            a = min(max(a, 0.0), 1.0)  # the residual speed never exceeds the impact speed
            rss = sum((a * v - y) ** 2 for v, (_, y) in zip(g, pts))
            if best is None or rss < best[3]:
                best = (a, p, vbl, rss)
    a, p, vbl, rss = best
    return a, p, vbl, math.sqrt(rss / len(pts)), len(perforating)


def fit_json(fit):
    if fit is None:
        return None
    # Three parameters: with fewer than four perforating points the fit passes through them
    # whatever the law, and only bounds the ballistic limit.
    return {"ballistic_limit_m_s": fit[2], "recht_ipson_a": fit[0], "recht_ipson_p": fit[1], "rms_m_s": fit[3],
            "perforating_points": fit[4], "determined": fit[4] >= 4}


def fit_curve(fit, vmax):
    a, p, vbl = fit[:3]
    xs = [vbl + (vmax - vbl) * k / 200.0 for k in range(201)]
    return xs, [a * (x ** p - vbl ** p) ** (1.0 / p) if x > vbl else 0.0 for x in xs]


def save(fig, ax, xlabel, ylabel, legend_size, path):
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=legend_size)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def load(path):
    with open(path) as f:
        return json.load(f)


def level_row(lv):
    m = lv["metrics"]
    c = m.get("conservation", {})
    return {"h_mm": 1e3 * lv["h"], "cells": "x".join(str(n) for n in lv["cells"]), "wall_s": lv["wall_s"],
            "cell_updates_per_s": lv["cell_updates_per_s"],
            "vr_m_s": num(m.get("residual_velocity_m_s")), "outcome": m.get("outcome", ""),
            "settled": bool(m.get("residual_settled")), "range_m_s": num(m.get("residual_range_m_s")),
            "end_velocity_m_s": num(m.get("projectile_end_velocity_m_s")),
            "plug_mass_g": num(m.get("plug_mass_g")), "plug_velocity_m_s": num(m.get("plug_velocity_m_s")),
            "plug_separation_us": num(m.get("plug_separation_time_us")),
            "kinetic_loss_pct": num(m.get("projectile_kinetic_loss_pct")), "dish_mm": num(m.get("plate_dish_mm")),
            "mass_pct": num(c.get("mass_pct")), "energy_pct": num(c.get("energy_pct")),
            "momentum_z_pct": num(c.get("momentum_z_pct"))}


def fmt(v):
    if isinstance(v, bool):
        return "yes" if v else "no"
    return "%.6g" % v if isinstance(v, float) else v


def write_csv(path, rows, header=None):
    with open(path, "w", newline="") as f:
        if header:
            f.write(header)
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        for r in rows:
            w.writerow({k: fmt(v) for k, v in r.items()})


def read_fronts(path):
    """crater-post's fronts_<nx>x<ny>.csv: {time_us: [(body, crack, [(r, z), ...]), ...]}."""
    if not os.path.exists(path):
        return {}
    fronts = {}
    with open(path) as f:
        for r in csv.DictReader(f):
            t = float(r["time_us"])
            key = (t, r["front"])
            fronts.setdefault(key, (r["body"], r["crack"] == "1", []))[2].append((float(r["r_mm"]), float(r["z_mm"])))
    by_time = {}
    for (t, _), front in sorted(fronts.items()):
        by_time.setdefault(t, []).append(front)
    return by_time


def draw_bodies(ax, fronts, xlim, ylim):
    """The bodies of one checkpoint: each front filled (the target blue, the projectile
    grey), its cracks cut out and outlined."""
    for body, crack, pts in sorted(fronts, key=lambda f: f[1]):  # cracks last, over their body
        r, z = [p[0] for p in pts], [p[1] for p in pts]
        if crack:
            ax.fill(r, z, color="white")
            ax.plot(r + r[:1], z + z[:1], "-", color="tab:red", lw=0.6)
        else:
            ax.fill(r, z, color="tab:blue" if body == "target" else "tab:gray", alpha=0.6, lw=0)
    ax.set_xlim(*xlim)
    ax.set_ylim(*ylim)
    ax.set_aspect("equal")
    ax.set_xlabel("r (mm)")


def sequence(fronts_csv, t_sep, path, title):
    """The bodies at the checkpoints spread over the run whose fronts crater-post wrote (it
    adds the plug's separation, t_sep, for crack_path: left out here unless it is one of
    them)."""
    by_time = read_fronts(fronts_csv)
    if not by_time:
        return
    times = sorted(by_time)
    if len(times) > 6:
        times = [t for t in times if not abs(t - t_sep) < 1e-6 * max(1.0, t)]
    picks = [times[round(k * (len(times) - 1) / 5.0)] for k in range(6)] if len(times) > 6 else times
    picks = sorted(set(picks))
    fig, axes = plt.subplots(1, len(picks), figsize=(2.4 * len(picks), 5), sharey=True)
    axes = list(axes) if len(picks) > 1 else [axes]
    for ax, t in zip(axes, picks):
        draw_bodies(ax, by_time[t], (0, 30), (0, 60))
        ax.set_title("%.0f us" % t, fontsize=9)
    axes[0].set_ylabel("z (mm)")
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def crack_path(fronts_csv, t_us, path, title):
    """The shear band's cracks at the plug's separation (t_us), close up around the
    projectile's edge."""
    by_time = read_fronts(fronts_csv)
    t = next((t for t in by_time if math.isfinite(t_us) and abs(t - t_us) < 1e-6 * max(1.0, t_us)), None)
    if t is None:
        return
    fig, ax = plt.subplots(figsize=(5, 6))
    draw_bodies(ax, by_time[t], (4, 20), (0, 40))
    ax.set_ylabel("z (mm)")
    ax.set_title("%s: cracks at %.0f us" % (title, t_us), fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def table(out, paper_path, runs):
    paper = read_paper(paper_path)
    rows, histories, fastest = [], [], None
    for run in runs:
        path = os.path.join(out, run, "post", "summary.json")
        lv = load(path)["levels"][-1]
        m = lv["metrics"]
        vi = num(m.get("impact_velocity_m_s"))
        exp, pap = paper.get(vi, (math.nan, math.nan))
        r = level_row(lv)
        row = {"vi_m_s": vi, "vr_experiment_m_s": exp, "vr_m_s": r["vr_m_s"], "vr_paper_m_s": pap,
               "error_m_s": r["vr_m_s"] - exp, "error_pct": 100 * (r["vr_m_s"] - exp) / exp if exp else math.nan}
        row.update({k: v for k, v in r.items() if k != "vr_m_s"})
        rows.append(row)
        if fastest is None or vi > fastest[0]["vi_m_s"]:
            fastest = (row, run)
        hist = os.path.join(out, run, "post", "projectile_%dx%d.csv" % tuple(lv["cells"]))
        if os.path.exists(hist):
            with open(hist) as f:
                h = [(float(a["t_s"]), float(a["projectile_velocity_m_s"])) for a in csv.DictReader(f)]
            histories.append((vi, h))
    rows.sort(key=lambda r: r["vi_m_s"])
    if fastest:
        r, run = fastest
        sequence(os.path.join(out, run, "post", "fronts_%s.csv" % r["cells"]), r["plug_separation_us"],
                 os.path.join(out, "sequence.png"), "%.0f m/s" % r["vi_m_s"])
    write_csv(os.path.join(out, "table6.csv"), rows,
              "# Table 6 of Wu et al. 2014 (residual velocity, m/s) against crater; error against the experiment\n")
    vi = [r["vi_m_s"] for r in rows]
    ours = recht_ipson(vi, [r["vr_m_s"] for r in rows])
    ev = sorted(paper)
    experiment = recht_ipson(ev, [paper[v][0] for v in ev])
    errors = [abs(r["error_pct"]) for r in rows if math.isfinite(r["error_pct"]) and r["vr_experiment_m_s"] > 0]
    summary = {"rows": rows, "fit": fit_json(ours), "experiment_fit": fit_json(experiment),
               "mean_abs_error_pct": sum(errors) / len(errors) if errors else None,
               "max_abs_error_pct": max(errors) if errors else None}
    with open(os.path.join(out, "summary.json"), "w") as f:
        json.dump(summary, f, indent=1, default=lambda v: None)
    fig, ax = plt.subplots(figsize=(6, 4.5))
    ax.plot(ev, [paper[v][0] for v in ev], "ks", label="experiment (Borvik et al.)")
    ax.plot(ev, [paper[v][1] for v in ev], "^", color="gray", mfc="none", label="Wu et al. 2014")
    ax.plot(vi, [r["vr_m_s"] for r in rows], "o", color="tab:red", label="crater")
    vmax = max(vi + ev)
    for fit, style, name in ((experiment, "k:", "experiment"), (ours, "r-", "crater")):
        if fit:
            xs, ys = fit_curve(fit, vmax)
            ax.plot(xs, ys, style, lw=1, label="%s fit: vbl %.0f m/s" % (name, fit[2]))
    save(fig, ax, "impact velocity (m/s)", "residual velocity (m/s)", 8, os.path.join(out, "residual.png"))
    if histories:
        fig, ax = plt.subplots(figsize=(6, 4.5))
        for v, h in sorted(histories):
            ax.plot([1e6 * t for t, _ in h], [u for _, u in h], lw=1, label="%.0f m/s" % v)
        save(fig, ax, "t (us)", "projectile velocity (m/s)", 7, os.path.join(out, "history.png"))
    print("plugging: %d speeds; table6.csv (vi, experiment, crater, paper, error %%):" % len(rows))
    for r in rows:
        print("  %5.0f  %6.1f  %6.1f  %6.1f  %+6.1f %%  %s" % (r["vi_m_s"], r["vr_experiment_m_s"], r["vr_m_s"],
                                                               r["vr_paper_m_s"], r["error_pct"], r["outcome"]))
    for name, fit in (("crater", ours), ("experiment", experiment)):
        if fit:
            print("  %s: Recht-Ipson a %.3f, p %.2f, ballistic limit %.1f m/s (rms %.1f m/s, %d perforating points%s)" %
                  (name, fit[0], fit[1], fit[2], fit[3], fit[4], "" if fit[4] >= 4 else ": underdetermined"))


def mesh(out, paper_path):
    paper = read_paper(paper_path)
    levels = load(os.path.join(out, "summary.json"))["levels"]
    if not levels:
        sys.exit("plugging.py: no level in %s/summary.json" % out)
    rows = [level_row(lv) for lv in levels]
    vi = num(levels[0]["metrics"].get("impact_velocity_m_s"))
    exp = paper.get(vi, (math.nan, math.nan))[0]
    write_csv(os.path.join(out, "mesh.csv"), rows,
              "# make plugging-mesh at %.0f m/s; the experiment's residual velocity: %.1f m/s\n" % (vi, exp))
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for ax, key in zip(axes, ("h_mm", "wall_s")):
        xs = [r[key] for r in rows]
        ax.plot(xs, [r["vr_m_s"] for r in rows], "o-", color="tab:red", label="residual velocity (m/s)")
        ax.plot(xs, [r["plug_velocity_m_s"] for r in rows], "s-", color="tab:blue", label="plug velocity (m/s)")
        ax.plot(xs, [10 * r["plug_mass_g"] for r in rows], "d-", color="tab:green", label="plug mass x 10 (g)")
        if math.isfinite(exp):
            ax.axhline(exp, ls=":", color="k", lw=1, label="experiment vr")
        ax.grid(alpha=0.3)
    axes[0].set_xlabel("cell size (mm)")
    axes[0].invert_xaxis()
    axes[1].set_xlabel("wall time (s)")
    axes[1].set_xscale("log")
    axes[1].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "mesh.png"), dpi=110)
    plt.close(fig)
    fine = min(rows, key=lambda r: r["h_mm"])
    fronts_csv = os.path.join(out, "fronts_%s.csv" % fine["cells"])
    label = "%.0f m/s, h = %.4g mm" % (vi, fine["h_mm"])
    sequence(fronts_csv, fine["plug_separation_us"], os.path.join(out, "sequence.png"), label)
    crack_path(fronts_csv, fine["plug_separation_us"], os.path.join(out, "cracks.png"), label)
    print("plugging-mesh at %.0f m/s (experiment %.1f m/s): h, vr, plug g, plug m/s, wall s" % (vi, exp))
    for r in rows:
        print("  %.4g mm  %6.1f  %5.2f  %6.1f  %7.1f" % (r["h_mm"], r["vr_m_s"], r["plug_mass_g"],
                                                        r["plug_velocity_m_s"], r["wall_s"]))


def main():
    if len(sys.argv) >= 5 and sys.argv[1] == "table":
        table(sys.argv[2], sys.argv[3], sys.argv[4:])
    elif len(sys.argv) == 4 and sys.argv[1] == "mesh":
        mesh(sys.argv[2], sys.argv[3])
    else:
        sys.exit(__doc__.split("\n\n")[1].split("table:")[0].strip())


if __name__ == "__main__":
    main()
