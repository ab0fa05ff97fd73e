#!/usr/bin/python3
"""A two-cell impact map (pipelines/impact-map/map.py: an al1100 sphere on an al1100 plate
at 0.1 and 6 km/s, CFL 0.5, coarse and short) tells each run as it went: map.csv has one
row per run with every column; a run counts as finished exactly when crater-solve exited 0
and reached the end time, with finite conservation errors (the slow one must: nothing in
it is hard); one that stopped has exit code 1, crater-solve's failure line and the step it
names; the fallbacks are counted; map.png and summary.json exist.
  check_impact_map.py MAP_DIR"""
import csv
import json
import math
import os
import sys

d = sys.argv[1]
failures = []


def need(ok, what):
    if not ok:
        failures.append(what)


rows = list(csv.DictReader(open(os.path.join(d, "map.csv"))))
need(len(rows) == 2, "%d rows in map.csv, expected 2" % len(rows))
need(os.path.getsize(os.path.join(d, "map.png")) > 1000, "map.png missing or empty")
summary = json.load(open(os.path.join(d, "summary.json")))
need(len(summary["runs"]) == 2, "summary.json: %d runs" % len(summary["runs"]))
for r in rows:
    label = "%s at %s km/s, cfl %s" % (r["pair"], r["speed_km_s"], r["cfl"])
    finished = r["finished"] == "yes"
    need(r["positivity_fallbacks"].isdigit(), label + ": positivity fallbacks not counted")
    if finished:
        need(r["exit_code"] == "0", label + ": finished with exit " + r["exit_code"])
        need(abs(float(r["reached_time_us"]) - float(r["end_time_us"])) < 1e-6, label + ": end time not reached")
        need(r["failure"] == "", label + ": a failure line on a finished run")
        for k in ("mass_pct", "energy_pct", "momentum_z_pct"):
            need(r[k] != "" and math.isfinite(float(r[k])), label + ": " + k + " not a number")
    else:
        need(r["exit_code"] == "1", label + ": stopped with exit " + r["exit_code"])
        need(r["failure"].startswith("crater-solve: run failure:"), label + ": failure line " + repr(r["failure"]))
        need(int(r["steps"]) > 0 and "step %s " % r["steps"] in r["failure"], label + ": step not the failure's")
        need(float(r["reached_time_us"]) < float(r["end_time_us"]), label + ": reached the end time yet stopped")
    print("%-28s finished %-3s exit %s, t %s us, energy %s %%, fallbacks %s %s" % (
        label, r["finished"], r["exit_code"], r["reached_time_us"], r["energy_pct"], r["positivity_fallbacks"],
        r["failure"][:80]))
slow = [r for r in rows if float(r["speed_km_s"]) == 0.1]
need(slow and slow[0]["finished"] == "yes", "the 0.1 km/s run did not finish")
if failures:
    sys.exit("FAILED:\n  " + "\n  ".join(failures))
print("impact map: consistent")
