#!/usr/bin/python3
"""make bench: the solver's cost figures, measured in one run, into OUT/summary.json.

  * bench-cese: CE/SE Euler throughput (cell updates/s) and its share of the bandwidth
    bound beside a triad, on 1 and 2 threads;
  * bench-solids: ns per cell update of each solid state, and its ratio to the Euler gas;
  * the multimaterial step through crater-pre and crater-solve: the Taylor cylinder
    (pipelines/multimaterial/taylor.toml, 80 x 208) and the plugging sketch
    (bench/scenes/plugging.toml, 0.5 mm), a fixed number of steps on 1 and 2 threads:
    wall time, cells/s, the 2-thread speed-up and the share of each stage of the step
    (crater-solve's stage report); the plugging sketch also at 0.1 mm for a few steps,
    projected to 100 us of simulated time;
  * cost where the material is: a copper box at rest, small in a large grid and filling
    it, ns per step per body cell.
With --baseline-bin the multimaterial runs are repeated with another build's programs in
the same run (its speed-up against this one: the ratio of wall times).

Timings on a shared machine are noisy: compare the ratios of one run, and repeat.

usage: run_bench.py --bin BIN --out DIR [--baseline-bin BIN] [--steps N] [--fine-steps N]
                    [--threads 1,2] [--quick]
"""
import argparse
import json
import os
import re
import subprocess
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
TAYLOR = os.path.join(ROOT, "pipelines", "multimaterial", "taylor.toml")
PLUGGING = os.path.join(HERE, "scenes", "plugging.toml")
BLOCK = os.path.join(ROOT, "pipelines", "multimaterial", "block.toml")

STOP = re.compile(r"^stop: .* at cycle (\d+), t = ([0-9.eE+-]+) s; (\d+) steps in ([0-9.]+) s")
STAGE = re.compile(r"^(.*) ([0-9.]+) % \(([0-9.]+) s\)$")


def run(cmd, threads):
    env = dict(os.environ, OMP_NUM_THREADS=str(threads), OMP_WAIT_POLICY="passive")
    p = subprocess.run(cmd, env=env, capture_output=True, text=True)
    if p.returncode != 0:
        raise SystemExit("bench: %s failed (exit %d): %s" % (" ".join(cmd), p.returncode,
                                                             (p.stderr or p.stdout).strip()[-400:]))
    return p.stdout


def solve(bin_dir, scene, sets, work, steps, threads):
    """crater-pre, then crater-solve for `steps` steps: the run's figures."""
    os.makedirs(work, exist_ok=True)
    pre = [os.path.join(bin_dir, "crater-pre"), scene, "-o", work, "--force", "-q"]
    for kv in sets + ["output.every=\"1 s\""]:
        pre += ["--set", kv]
    run(pre, threads)
    out = run([os.path.join(bin_dir, "crater-solve"), os.path.join(work, "0000.h5"),
               "--steps", str(steps), "--threads", str(threads)], threads)
    r = {"threads": threads, "steps": None}
    for line in out.splitlines():
        m = STOP.match(line)
        if m:
            r.update(cycle=int(m.group(1)), t_s=float(m.group(2)), steps=int(m.group(3)),
                     wall_s=float(m.group(4)))
        if line.startswith("  stages:"):
            stages = {}
            for part in line[len("  stages:"):].split(","):
                s = STAGE.match(part.strip())
                if s:
                    stages[s.group(1)] = {"share": float(s.group(2)) / 100, "seconds": float(s.group(3))}
            r["stages"] = stages
            others = [(k, v["share"]) for k, v in stages.items() if k != "march"]
            if others:  # (an older build's report gives no seconds: no stages here)
                r["largest_stage_besides_march"] = max(others, key=lambda kv: kv[1])
    if r["steps"] is None:
        raise SystemExit("bench: no stop line from crater-solve on %s" % scene)
    return r


def cells_of(sets):
    for kv in sets:
        if kv.startswith("grid.cells="):
            a, b = json.loads(kv.split("=", 1)[1])
            return a, b
    raise ValueError("no grid.cells in %s" % sets)


def multimaterial_case(name, scene, sets, args, work):
    nx, ny = cells_of(sets)
    case = {"scene": os.path.relpath(scene, ROOT), "cells": [nx, ny], "sets": sets, "runs": {}}
    builds = [("this", args.bin)] + ([("baseline", args.baseline_bin)] if args.baseline_bin else [])
    for label, bin_dir in builds:
        for t in args.threads:
            r = solve(bin_dir, scene, sets, os.path.join(work, "%s-%s-t%d" % (name, label, t)), args.steps, t)
            r["cells_per_s"] = nx * ny * r["steps"] / r["wall_s"]
            r["wall_s_per_step"] = r["wall_s"] / r["steps"]
            case["runs"]["%s_t%d" % (label, t)] = r
            print("  %-9s %-8s %d thread(s): %4d steps, %7.2f s, %.3e cells/s" %
                  (name, label, t, r["steps"], r["wall_s"], r["cells_per_s"]))
    runs = case["runs"]
    if "this_t1" in runs and "this_t2" in runs:
        case["speedup_2_threads"] = runs["this_t1"]["wall_s"] / runs["this_t2"]["wall_s"]
    for t in args.threads:
        if "baseline_t%d" % t in runs:
            case["speedup_over_baseline_t%d" % t] = runs["baseline_t%d" % t]["wall_s"] / runs["this_t%d" % t]["wall_s"]
    return case


def material_cost(args, work):
    """A copper box at rest, small in a large grid and filling it: ns per step per body
    cell on one thread (the band around the small box is part of its cost)."""
    n = 48 if args.quick else 240
    small = n // 6
    out = {"grid": [n, n], "steps": args.steps, "threads": 1}
    for label, lo, hi in (("small_body", n // 2 - small // 2, n // 2 + small // 2), ("filling", 0, n)):
        h = 20.0 / n
        sets = ["grid.cells=[%d, %d]" % (n, n), 'grid.upper=["20 mm", "20 mm"]',
                'body.block.lower=["%.9g mm", "%.9g mm"]' % (lo * h, lo * h),
                'body.block.upper=["%.9g mm", "%.9g mm"]' % (hi * h, hi * h),
                "body.block.velocity=[0.0, 0.0]"]
        r = solve(args.bin, BLOCK, sets, os.path.join(work, "cost-" + label), args.steps, 1)
        body_cells = (hi - lo) ** 2
        r["body_cells"] = body_cells
        r["ns_per_body_cell_step"] = 1e9 * r["wall_s"] / (r["steps"] * body_cells)
        r["ns_per_grid_cell_step"] = 1e9 * r["wall_s"] / (r["steps"] * n * n)
        out[label] = r
        print("  cost      %-10s %6d body cells of %d: %.1f ns per body cell and step" %
              (label, body_cells, n * n, r["ns_per_body_cell_step"]))
    out["small_over_filling_per_body_cell"] = (out["small_body"]["ns_per_body_cell_step"] /
                                              out["filling"]["ns_per_body_cell_step"])
    return out


def main():
    ap = argparse.ArgumentParser(description="make bench: solver cost figures into OUT/summary.json")
    ap.add_argument("--bin", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--baseline-bin", default="")
    ap.add_argument("--steps", type=int, default=60, help="steps of each multimaterial run")
    ap.add_argument("--fine-steps", type=int, default=20, help="steps of the plugging sketch at 0.1 mm (0: none)")
    ap.add_argument("--threads", default="1,2")
    ap.add_argument("--quick", action="store_true", help="tiny sizes: a smoke test of the bench itself")
    args = ap.parse_args()
    args.threads = [int(x) for x in args.threads.split(",")]
    os.makedirs(args.out, exist_ok=True)
    work = os.path.join(args.out, "work")
    t0 = time.time()
    summary = {"host_cores": os.cpu_count(), "note": "one run; a shared machine: compare ratios within it"}

    print("bench-cese")
    cese_json = os.path.join(args.out, "cese.json")
    sizes = "64,128" if args.quick else "256,512,1024"
    run([os.path.join(args.bin, "bench-cese"), "--sizes", sizes, "--threads", ",".join(map(str, args.threads)),
         "--seconds", "0.2" if args.quick else "1.0", "--json", cese_json], 1)
    cese = json.load(open(cese_json))
    summary["cese"] = cese
    rows = cese.get("runs", [])
    summary["cese_best"] = {
        "t%d" % t: max(([r for r in rows if r["threads"] == t]), key=lambda r: r["cell_updates_per_s"])
        for t in args.threads if any(r["threads"] == t for r in rows)}

    print("bench-solids")
    solids_json = os.path.join(args.out, "solids.json")
    run([os.path.join(args.bin, "bench-solids"), "--cells", "32" if args.quick else "128",
         "--steps", "4" if args.quick else "40", "--json", solids_json], 1)
    solids = json.load(open(solids_json))
    gas = solids["results"][0]["ns_per_cell_update"]
    solids["ratio_to_euler_gas"] = {r["state"]: r["ns_per_cell_update"] / gas for r in solids["results"]}
    summary["solids"] = solids

    print("multimaterial")
    steps = 3 if args.quick else args.steps
    args.steps = steps
    taylor = ["grid.cells=[20, 52]"] if args.quick else ["grid.cells=[80, 208]"]
    plug = ["grid.cells=[16, 40]"] if args.quick else ["grid.cells=[80, 200]"]
    summary["multimaterial"] = {
        "steps": steps,
        "taylor": multimaterial_case("taylor", TAYLOR, taylor, args, work),
        "plugging": multimaterial_case("plugging", PLUGGING, plug, args, work),
    }
    if args.fine_steps > 0 and not args.quick:
        # 0.1 mm: a few steps on the most threads, projected to 100 us.
        t = max(args.threads)
        r = solve(args.bin, PLUGGING, ["grid.cells=[400, 1000]"], os.path.join(work, "plugging-fine"),
                  args.fine_steps, t)
        dt = r["t_s"] / r["steps"]
        r["dt_s"] = dt
        r["projected_wall_s_100us"] = r["wall_s"] / r["steps"] * (100e-6 / dt)
        r["projection"] = ("wall per step of this run times 100 us over its mean step; the step "
                           "shrinks as the contact compresses, so the projection is a lower bound")
        summary["multimaterial"]["plugging_0.1mm"] = r
        print("  plugging 0.1 mm, %d threads: %d steps, %.2f s; projected %.0f s per 100 us" %
              (t, r["steps"], r["wall_s"], r["projected_wall_s_100us"]))

    print("cost where the material is")
    summary["material_cost"] = material_cost(args, work)
    summary["bench_wall_s"] = time.time() - t0
    with open(os.path.join(args.out, "summary.json"), "w") as f:
        json.dump(summary, f, indent=2)
    print("bench: %s (%.0f s)" % (os.path.join(args.out, "summary.json"), summary["bench_wall_s"]))


if __name__ == "__main__":
    main()
