#!/usr/bin/python3
"""Restart tests: a run restarted from a checkpoint gives bit for bit the checkpoints of
an uninterrupted run (DESIGN.md section 1).

  restart_test.py --bin DIR --work DIR --scene SCENE.toml MODE

MODE
  bit_for_bit   A: 40 steps straight; B: 20 steps, then 20 more from B's last checkpoint
  from_earlier  A: 40 steps straight; C: from A's checkpoints before the last (each one
                that is not the last), to cycle 40 again, into a fresh folder
  chained       A: 40 steps straight; D: 40 steps in legs of 7 steps, each leg a new
                process restarting from the previous leg's last checkpoint
Each compares, for every checkpoint name both runs wrote, the whole file as
tests/checkpoint_diff.py does: every group and dataset (dtype, shape, bytes, filters) and
every attribute of every object, the root's cycle, time, dt, output_index and
next_output_time among them.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys

import h5py

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from checkpoint_diff import differences  # noqa: E402

STEPS = 40
CKPT = re.compile(r"^[0-9]{4,}\.h5$")


def sh(cmd):
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=60)
    if p.returncode != 0:
        sys.exit("FAILED: %s exited %d\n%s%s" % (" ".join(cmd), p.returncode,
                                                  p.stdout.decode(), p.stderr.decode()))
    return p


def checkpoints(folder):
    return sorted(n for n in os.listdir(folder) if CKPT.match(n))


def last(folder):
    return os.path.join(folder, checkpoints(folder)[-1])


def cycle(path):
    with h5py.File(path, "r") as f:
        return int(f.attrs["cycle"][0])


def compare(pa, pb, ignore=()):
    """Differences between two checkpoints, as a list of lines (empty: bit for bit equal)."""
    return differences(pa, pb, ignore)


def compare_runs(a_dir, b_dir, label, required):
    names = sorted(set(checkpoints(a_dir)) & set(checkpoints(b_dir)))
    failed = 0
    for n in required:
        if n not in names:
            print("FAILED: %s: %s is not in both runs (A: %s, %s: %s)"
                  % (label, n, checkpoints(a_dir), label, checkpoints(b_dir)))
            failed += 1
    for n in names:
        pa, pb = os.path.join(a_dir, n), os.path.join(b_dir, n)
        diffs = compare(pa, pb)
        same_bytes = open(pa, "rb").read() == open(pb, "rb").read()
        if diffs:
            failed += 1
            print("FAILED: %s %s (cycle %d) differs from A's:\n  %s" % (label, n, cycle(pa), "\n  ".join(diffs[:20])))
        else:
            print("ok: %s %s (cycle %d) equals A's bit for bit%s" % (label, n, cycle(pa),
                  "" if same_bytes else " (datasets and attributes; the files' bytes differ)"))
    return failed


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--scene", required=True)
    ap.add_argument("mode", choices=["bit_for_bit", "from_earlier", "chained"])
    o = ap.parse_args()
    pre, solve = os.path.join(o.bin, "crater-pre"), os.path.join(o.bin, "crater-solve")
    work = os.path.join(o.work, o.mode)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    d = {k: os.path.join(work, k) for k in "ABCD"}

    # A: the uninterrupted run.
    sh([pre, o.scene, "-o", d["A"], "-q"])
    start = os.path.join(work, "0000.h5")
    shutil.copyfile(os.path.join(d["A"], "0000.h5"), start)
    sh([solve, start, "--steps", str(STEPS), "-o", d["A"], "-q"])
    a_final = last(d["A"])
    if cycle(a_final) != STEPS:
        sys.exit("FAILED: A's last checkpoint %s is at cycle %d, not %d" % (a_final, cycle(a_final), STEPS))
    if not compare(start, a_final):
        sys.exit("FAILED: A's last checkpoint equals checkpoint 0: the run did not move anything")
    a_all = checkpoints(d["A"])
    print("A: %s" % ", ".join("%s (cycle %d)" % (n, cycle(os.path.join(d["A"], n))) for n in a_all))
    failed = 0

    if o.mode == "bit_for_bit":
        os.makedirs(d["B"])
        shutil.copyfile(start, os.path.join(d["B"], "0000.h5"))
        sh([solve, os.path.join(d["B"], "0000.h5"), "--steps", str(STEPS // 2), "-q"])
        mid = last(d["B"])
        if cycle(mid) != STEPS // 2:
            sys.exit("FAILED: B's first leg ended at cycle %d, not %d" % (cycle(mid), STEPS // 2))
        sh([solve, mid, "--steps", str(STEPS - STEPS // 2), "-q"])
        print("B: restarted from %s (cycle %d): %s" % (os.path.basename(mid), cycle(mid), checkpoints(d["B"])))
        failed += compare_runs(d["A"], d["B"], "B", required=[os.path.basename(a_final)])
        if checkpoints(d["A"]) != checkpoints(d["B"]):
            print("FAILED: A wrote %s, B wrote %s" % (checkpoints(d["A"]), checkpoints(d["B"])))
            failed += 1

    elif o.mode == "from_earlier":
        earlier = [n for n in a_all if n != os.path.basename(a_final)]
        if len(earlier) < 3:
            sys.exit("FAILED: A wrote too few checkpoints to restart from: %s" % a_all)
        for n in earlier[1:]:  # 0000 is the start of A itself
            c = os.path.join(d["C"], n[:-3])
            os.makedirs(c)
            shutil.copyfile(os.path.join(d["A"], n), os.path.join(c, n))
            k = cycle(os.path.join(c, n))
            sh([solve, os.path.join(c, n), "--steps", str(STEPS - k), "-q"])
            print("C: restarted from A's %s (cycle %d): %s" % (n, k, checkpoints(c)))
            later = [m for m in a_all if m > n]
            failed += compare_runs(d["A"], c, "C from " + n, required=later)

    else:  # chained
        os.makedirs(d["D"])
        shutil.copyfile(start, os.path.join(d["D"], "0000.h5"))
        legs = 0
        while cycle(last(d["D"])) < STEPS:
            here = last(d["D"])
            sh([solve, here, "--steps", str(min(7, STEPS - cycle(here))), "-q"])
            legs += 1
        print("D: %d legs: %s" % (legs, checkpoints(d["D"])))
        # Each leg writes a final checkpoint off the schedule, so the names differ from A's;
        # compare by cycle where both wrote one.
        by_cycle = {cycle(os.path.join(d["D"], n)): n for n in checkpoints(d["D"])}
        common = 0
        for n in a_all:
            k = cycle(os.path.join(d["A"], n))
            if k in by_cycle and k > 0:
                common += 1
                # output_index counts the extra checkpoints of the legs, so it may differ.
                diffs = compare(os.path.join(d["A"], n), os.path.join(d["D"], by_cycle[k]),
                                ignore=["/:output_index"])
                if diffs:
                    failed += 1
                    print("FAILED: D %s (cycle %d) differs from A's %s:\n  %s" % (by_cycle[k], k, n, "\n  ".join(diffs[:20])))
                else:
                    print("ok: D %s (cycle %d) equals A's %s bit for bit (output_index aside)" % (by_cycle[k], k, n))
        if STEPS not in by_cycle or common < 3:
            print("FAILED: D has too few checkpoints at A's cycles (%d)" % common)
            failed += 1

    print("FAILED: %d comparison(s)" % failed if failed else "all equal")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
