#!/usr/bin/python3
"""make impact-map: which sphere-on-plate impacts the multimaterial mode survives.

A sphere on a plate (sphere-plate.toml, r-z): al1100 on al1100, and a soda-lime glass
sphere on al1100 (JH-2 and the polynomial EOS, the paper's spall projectile),
at every impact speed and CFL number of the map, on a coarse grid. Per run: whether it
reached the end time, crater-solve's exit code and, where it stopped, its failure line;
the conservation error of the budgets (crater-post's metrics.conservation: mass, energy,
axial momentum, with what left through the open sides and what the wall took; for a run
that stopped, up to its last checkpoint); the positivity fallbacks the solvers used (the
solution elements reduced to constants, crater-solve's count); crater-pre's warnings.
Writes DIR/map.csv, DIR/map.png and DIR/summary.json; each run in DIR/<pair>-v<speed>-cfl<cfl>/.

usage: map.py --bin BIN --out DIR [--speeds 0.1 0.5 ...] [--cfls 0.3 ...] [--pairs al glass]
              [--cell-size MM] [--end-time US] [--jobs N] [--set KEY=VALUE ...]
"""
import argparse
import concurrent.futures as cf
import csv
import json
import math
import os
import re
import subprocess

HERE = os.path.dirname(os.path.abspath(__file__))
SCENE = os.path.join(HERE, "sphere-plate.toml")
SPEEDS_KM_S = (0.1, 0.5, 1, 2, 4, 6, 8, 10, 12)
CFLS = (0.3, 0.5, 0.7, 0.9)
# The sphere's material per pair (the plate is al1100 throughout).
PAIRS = {"al": "al", "glass": "glass"}
COLUMNS = ("pair", "speed_km_s", "cfl", "finished", "exit_code", "end_time_us", "reached_time_us", "steps",
           "mass_pct", "energy_pct", "momentum_z_pct", "energy_pct_max_abs", "positivity_fallbacks",
           "pre_warnings", "failure")


def run_one(a, pair, speed, cfl):
    d = os.path.join(a.out, "%s-v%g-cfl%g" % (pair, speed, cfl))
    run = os.path.join(d, "run")
    env = dict(os.environ, OMP_NUM_THREADS="1")
    sets = ["body.sphere.material=%s" % PAIRS[pair], 'body.sphere.velocity=[0, "-%g km/s"]' % speed,
            "solver.cfl=%g" % cfl, 'grid.cell_size="%g mm"' % a.cell_size, 'scene.end_time="%g us"' % a.end_time,
            # Checkpoints often enough that a run that stops early leaves a budget history.
            'output={ every = "%g us" }' % (a.end_time / 20)]
    sets += a.set
    pre = subprocess.run([os.path.join(a.bin, "crater-pre"), SCENE, "-o", run, "--force", "-q"] +
                         [w for kv in sets for w in ("--set", kv)], capture_output=True, text=True, env=env)
    out = {"pair": pair, "speed_km_s": speed, "cfl": cfl, "end_time_us": a.end_time,
           "pre_warnings": " | ".join(l for l in pre.stderr.splitlines() if "warning" in l)}
    if pre.returncode != 0:
        out.update(finished=False, exit_code=pre.returncode, failure="crater-pre: " + pre.stderr.strip())
        return out
    solve = subprocess.run([os.path.join(a.bin, "crater-solve"), os.path.join(run, "0000.h5")],
                           capture_output=True, text=True, env=env)
    with open(os.path.join(d, "solve.log"), "w") as f:
        f.write(solve.stdout + solve.stderr)
    out["exit_code"] = solve.returncode
    out["finished"] = solve.returncode == 0
    fail = [l for l in solve.stderr.splitlines() if l.startswith("crater-solve:")]
    out["failure"] = fail[-1] if fail and solve.returncode != 0 else ""
    # Fallbacks: the end-of-run report, or the count the failure line carries.
    m = re.findall(r"positivity fallbacks so far: ([^)\n]*)", solve.stdout + solve.stderr)
    out["positivity_fallbacks"] = sum(int(x) for x in re.findall(r"\S+ (\d+)", m[-1])) if m else ""
    # The conservation error of what the run wrote (up to the last good checkpoint).
    post_dir = os.path.join(d, "post")
    post = subprocess.run([os.path.join(a.bin, "crater-post"), run, "-o", post_dir, "-q", "--no-vtk", "--no-plot"],
                          capture_output=True, text=True, env=env)
    if post.returncode == 0:
        lv = json.load(open(os.path.join(post_dir, "summary.json")))["levels"][0]
        out["reached_time_us"] = lv["time"] * 1e6
        # Steps: of the finished run (its log), or the step the failure line names.
        at = re.search(r"at step (\d+)", out["failure"])
        out["steps"] = int(at.group(1)) if at and not out["finished"] else lv["steps"]
        if lv["time"] > 0:  # a run that stopped before its first output has no history
            c = lv["metrics"]["conservation"]
            for k in ("mass_pct", "energy_pct", "momentum_z_pct", "energy_pct_max_abs"):
                out[k] = c.get(k)
    else:
        out["failure"] = (out["failure"] + " | crater-post: " + post.stderr.strip()).strip(" |")
    # Keep the first and the last checkpoint (to look at, or restart from); the map has
    # read the rest.
    ckpts = sorted(f for f in os.listdir(run) if re.fullmatch(r"\d{4,}\.h5", f))
    for f in ckpts[1:-1]:
        os.remove(os.path.join(run, f))
    return out


def value(x):
    if x is None or x == "":
        return ""
    if isinstance(x, bool):
        return "yes" if x else "no"
    if isinstance(x, float):
        return "%.6g" % x
    return str(x)


def draw(path, runs, pairs, speeds, cfls):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(pairs), figsize=(1.0 + 0.95 * len(speeds) * len(pairs), 1.2 + 0.75 * len(cfls)),
                             squeeze=False)
    for ax, pair in zip(axes[0], pairs):
        for r in runs:
            if r["pair"] != pair:
                continue
            x, y = speeds.index(r["speed_km_s"]), cfls.index(r["cfl"])
            colour = "#4caf50" if r.get("finished") else "#e53935"
            ax.add_patch(plt.Rectangle((x - 0.5, y - 0.5), 1, 1, color=colour, ec="white"))
            e = r.get("energy_pct")
            text = ("dE %+.2g%%" % e) if isinstance(e, float) and math.isfinite(e) else "dE -"
            if not r.get("finished"):
                text = "exit %s, t %s us\n%s" % (r.get("exit_code"), value(r.get("reached_time_us")), text)
            fb = r.get("positivity_fallbacks")
            if fb not in ("", None):
                text += "\nfb %s" % fb
            ax.text(x, y, text, ha="center", va="center", fontsize=6)
        ax.set_xlim(-0.5, len(speeds) - 0.5)
        ax.set_ylim(-0.5, len(cfls) - 0.5)
        ax.set_xticks(range(len(speeds)), ["%g" % s for s in speeds])
        ax.set_yticks(range(len(cfls)), ["%g" % c for c in cfls])
        ax.set_xlabel("impact speed (km/s)")
        ax.set_ylabel("CFL")
        ax.set_title("%s sphere on al1100 plate" % ("al1100" if pair == "al" else "soda-lime glass"),
                     fontsize=9)
    fig.suptitle("impact map: green finished, red stopped (t: its last checkpoint); dE: energy conservation error "
                 "(stopped runs: to their last checkpoint); fb: positivity fallbacks",
                 fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=130)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--speeds", type=float, nargs="+", default=list(SPEEDS_KM_S), help="km/s")
    ap.add_argument("--cfls", type=float, nargs="+", default=list(CFLS))
    ap.add_argument("--pairs", nargs="+", default=list(PAIRS), choices=list(PAIRS))
    ap.add_argument("--cell-size", type=float, default=0.4, help="mm")
    ap.add_argument("--end-time", type=float, default=2.0, help="us")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="a scene override for crater-pre after the map's own (repeatable)")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    jobs = [(p, s, c) for p in a.pairs for s in a.speeds for c in a.cfls]
    with cf.ThreadPoolExecutor(a.jobs) as pool:
        runs = list(pool.map(lambda j: run_one(a, *j), jobs))
    with open(os.path.join(a.out, "map.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(COLUMNS)
        for r in runs:
            w.writerow([value(r.get(k)) for k in COLUMNS])
    finished = sum(1 for r in runs if r.get("finished"))
    with open(os.path.join(a.out, "summary.json"), "w") as f:
        json.dump({"case": "impact-map", "scene": os.path.relpath(SCENE, os.path.dirname(HERE)),
                   "cell_size_mm": a.cell_size, "end_time_us": a.end_time, "speeds_km_s": a.speeds, "cfls": a.cfls,
                   "pairs": a.pairs, "finished": finished, "runs": runs}, f, indent=2)
    draw(os.path.join(a.out, "map.png"), runs, a.pairs, a.speeds, a.cfls)
    print("impact-map: %d of %d runs finished; %s" % (finished, len(runs), os.path.join(a.out, "map.csv")))


if __name__ == "__main__":
    main()
