#!/usr/bin/python3
"""Kill tests: a checkpoint under a final name (NNNN.h5) is always complete.

  kill_test.py --bin DIR --work DIR --scene SCENE.toml sigkill [--kills N] [--seed S]
      crater-solve writes a checkpoint every step; it is SIGKILLed at N random moments,
      each run restarting from the highest-numbered checkpoint the last one left. After
      each kill the highest NNNN.h5 must open, every dataset must read (HDF5 checks its
      Fletcher32 sum), crater-post --verify must accept it (when build/bin has crater-post),
      and every other NNNN.h5 the run left must be complete too. A kill landed inside a
      write when the killed process left its temporary file (.NNNN.h5.tmp<pid>) and no
      NNNN.h5: at least one kill must have, or the test proves nothing. Temporary files
      are counted, reported and removed. Last, the survivor (the highest checkpoint, at
      cycle c, made by the chain of killed runs) and a clean restart from it 3 steps on must
      equal an uninterrupted run's checkpoints bit for bit (tests/checkpoint_diff.py).
  kill_test.py --bin DIR --work DIR --scene SCENE.toml sigterm [--seed S]
      SIGTERM and SIGINT during a run: crater-solve writes a checkpoint of the state it
      stopped at and exits 0; that checkpoint restarts, and the restarted run equals an
      uninterrupted one bit for bit (output_index aside: the stop adds a checkpoint).
"""
import argparse
import os
import random
import re
import shutil
import signal
import subprocess
import sys
import time

import h5py

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from checkpoint_diff import differences  # noqa: E402

CKPT = re.compile(r"^[0-9]{4,}\.h5$")
TEMPORARY = re.compile(r"^\.([0-9]{4,}\.h5)\.tmp([0-9]+)$")  # core/checkpoint.cpp's name


def checkpoints(folder):
    return sorted(n for n in os.listdir(folder) if CKPT.match(n))


def verify_h5(path):
    """Reads the whole checkpoint with h5py; returns a list of problems."""
    problems = []
    try:
        with h5py.File(path, "r") as f:
            if f.attrs.get("format") != b"crater-checkpoint":
                problems.append("format attribute is %r" % f.attrs.get("format"))
            for k in ("schema_version", "cycle", "time", "dt", "output_index", "scene"):
                if k not in f.attrs:
                    problems.append("root attribute %s missing" % k)
            count = [0]

            def visit(name, obj):
                if isinstance(obj, h5py.Dataset):
                    if not obj.fletcher32:
                        problems.append("dataset %s has no Fletcher32 filter" % name)
                    obj[()]  # raises OSError on a checksum mismatch or missing data
                    count[0] += 1

            f.visititems(visit)
            for top in ("grid", "fields", "fronts"):
                if top not in f:
                    problems.append("/%s missing" % top)
            if count[0] < 3:
                problems.append("only %d datasets" % count[0])
    except Exception as e:  # noqa: BLE001 - any failure to read is the finding
        problems.append("unreadable: %s: %s" % (type(e).__name__, e))
    return problems


def crater_post_verify(bin_dir, path):
    post = os.path.join(bin_dir, "crater-post")
    if not os.access(post, os.X_OK):
        return None
    p = subprocess.run([post, "--verify", path], stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=60)
    return p.returncode, p.stderr.decode(errors="replace").strip()


def attr_cycle(path):
    with h5py.File(path, "r") as f:
        return int(f.attrs["cycle"][0])


def fail(msg):
    print("FAILED: " + msg)
    sys.exit(1)


def run_sigkill(o, pre, solve, work):
    rng = random.Random(o.seed)
    run_dir = os.path.join(work, "run")
    p = subprocess.run([pre, o.scene, "-o", run_dir, "-q"], stderr=subprocess.PIPE)
    if p.returncode != 0:
        fail("crater-pre: %s" % p.stderr.decode())
    post_checked = post_skipped = 0
    hit_write = []  # delays of the kills that landed inside a write
    seen_tmp = set()
    t_start = time.monotonic()
    for k in range(o.kills):
        start = os.path.join(run_dir, checkpoints(run_dir)[-1])
        before = set(checkpoints(run_dir))
        # Every fourth kill comes at a random moment after the start (often while the
        # checkpoint is read); the others at a random moment after the run's first write
        # began (its first temporary file appeared), whatever the machine's load.
        old_tmp = set(n for n in os.listdir(run_dir) if n.startswith("."))
        proc = subprocess.Popen([solve, start, "-q"], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        t0 = time.monotonic()
        if k % 4 == 3:
            delay = rng.uniform(0.0, 0.15)
        else:
            while time.monotonic() - t0 < 20 and proc.poll() is None:
                if any(n.startswith(".") and n not in old_tmp for n in os.listdir(run_dir)):
                    break
                time.sleep(0.002)
            delay = time.monotonic() - t0 + rng.uniform(0.0, 0.25)
        time.sleep(max(0.0, delay - (time.monotonic() - t0)))
        if proc.poll() is not None:
            fail("kill %d: crater-solve exited by itself (code %s) before the kill: %s"
                 % (k, proc.returncode, proc.stderr.read().decode()))
        proc.send_signal(signal.SIGKILL)
        proc.wait()
        err = proc.stderr.read().decode()
        if err:
            fail("kill %d: crater-solve wrote to stderr: %s" % (k, err))
        names = checkpoints(run_dir)
        new = [n for n in names if n not in before]
        tmp = sorted(n for n in os.listdir(run_dir) if n.startswith(".") and n not in seen_tmp)
        seen_tmp.update(tmp)
        # Inside a write: this process's temporary file is there and was never renamed.
        inside = [n for n in tmp if TEMPORARY.match(n) and int(TEMPORARY.match(n).group(2)) == proc.pid
                  and TEMPORARY.match(n).group(1) not in names]
        if inside:
            hit_write.append(delay)
        # Every new file under a final name must be complete; the highest one above all.
        highest = os.path.join(run_dir, names[-1])
        for n in sorted(set(new) | {names[-1]}):
            problems = verify_h5(os.path.join(run_dir, n))
            if problems:
                fail("kill %d after %.3f s: %s is under a final name but broken: %s"
                     % (k, delay, n, "; ".join(problems)))
        r = crater_post_verify(o.bin, highest)
        if r is None:
            post_skipped += 1
        elif r[0] != 0:
            fail("kill %d: crater-post --verify %s exited %d: %s" % (k, highest, r[0], r[1]))
        else:
            post_checked += 1
        print("kill %2d at %.3f s: restarted from %s, wrote %d checkpoint(s), highest %s (cycle %d) verified; "
              "%s; temporary files left: %s"
              % (k, delay, os.path.basename(start), len(new), names[-1], attr_cycle(highest),
                 "inside the write of " + TEMPORARY.match(inside[0]).group(1) if inside else "between writes",
                 ", ".join(tmp) if tmp else "none"))
        # Keep the folder small: older checkpoints are verified and no longer needed.
        for n in names[:-1]:
            if n != "0000.h5":
                os.remove(os.path.join(run_dir, n))
        for n in tmp:  # counted above; a few MB each
            os.remove(os.path.join(run_dir, n))
    final = checkpoints(run_dir)[-1]
    if attr_cycle(os.path.join(run_dir, final)) == 0:
        fail("no run got past cycle 0: the kills came before any write")
    print("%d kills in %.1f s; %d of them inside a write (at %s s); "
          "%d temporary files left in all; crater-post --verify: %s"
          % (o.kills, time.monotonic() - t_start, len(hit_write), ", ".join("%.3f" % d for d in hit_write),
             len(seen_tmp), "%d checked" % post_checked if post_checked else "skipped (no build/bin/crater-post)"))
    if not hit_write:
        fail("no kill landed inside a checkpoint write: the test did not test what it claims")
    survivor_matches_uninterrupted(solve, run_dir, final, work)
    return 0


def survivor_matches_uninterrupted(solve, run_dir, final, work, more=3):
    """The survivor of the kills, and a clean restart from it `more` steps on, equal an
    uninterrupted run from checkpoint 0 at the same cycles, bit for bit."""
    survivor = os.path.join(run_dir, final)
    c = attr_cycle(survivor)
    p = subprocess.run([solve, survivor, "--steps", str(more), "-q"], stderr=subprocess.PIPE, text=True)
    if p.returncode != 0:
        fail("restarting from the survivor %s failed (%d): %s" % (final, p.returncode, p.stderr))
    restarted = checkpoints(run_dir)[-1]
    straight = os.path.join(work, "straight")
    os.makedirs(straight)
    shutil.copyfile(os.path.join(run_dir, "0000.h5"), os.path.join(straight, "0000.h5"))
    p = subprocess.run([solve, os.path.join(straight, "0000.h5"), "--steps", str(c + more), "-q"],
                       stderr=subprocess.PIPE, text=True)
    if p.returncode != 0:
        fail("the uninterrupted run failed (%d): %s" % (p.returncode, p.stderr))
    for name, label in ((final, "the survivor"), (restarted, "its restart")):
        if not os.path.exists(os.path.join(straight, name)):
            fail("the uninterrupted run wrote no %s (%s)" % (name, label))
        diffs = differences(os.path.join(straight, name), os.path.join(run_dir, name))
        if diffs:
            fail("%s %s differs from the uninterrupted run's:\n  %s" % (label, name, "\n  ".join(diffs[:20])))
    print("the survivor %s (cycle %d) and its restart %s (cycle %d) equal the uninterrupted run bit for bit"
          % (final, c, restarted, attr_cycle(os.path.join(run_dir, restarted))))


def run_sigterm(o, pre, solve, work):
    rng = random.Random(o.seed)
    base = os.path.join(work, "start")
    p = subprocess.run([pre, o.scene, "-o", base, "-q"], stderr=subprocess.PIPE)
    if p.returncode != 0:
        fail("crater-pre: %s" % p.stderr.decode())
    for sig in (signal.SIGTERM, signal.SIGINT, signal.SIGTERM, signal.SIGINT):
        tag = "%s-%d" % (sig.name, rng.randrange(10**6))
        d = os.path.join(work, tag)
        os.makedirs(d)
        shutil.copyfile(os.path.join(base, "0000.h5"), os.path.join(d, "0000.h5"))
        proc = subprocess.Popen([solve, os.path.join(d, "0000.h5")], stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, text=True)
        # Signal only once the time loop runs (its handlers are set up by then): after the
        # first scheduled checkpoint, then a random moment later.
        line = proc.stdout.readline()
        while line and "wrote" not in line:
            line = proc.stdout.readline()
        if not line:
            fail("%s: crater-solve ended before its first checkpoint: %s" % (tag, proc.stderr.read()))
        time.sleep(rng.uniform(0.0, 0.3))
        proc.send_signal(sig)
        try:
            out, err = proc.communicate(timeout=20)
        except subprocess.TimeoutExpired:
            proc.kill()
            fail("%s: crater-solve did not stop within 20 s of %s" % (tag, sig.name))
        if proc.returncode != 0:
            fail("%s: exit code %d after %s, expected 0; stderr: %s" % (tag, proc.returncode, sig.name, err))
        m = re.search(r"stop: (\w+) at cycle (\d+)", out)
        if not m or m.group(1) != sig.name:
            fail("%s: no 'stop: %s at cycle N' line; stdout ends: %s" % (tag, sig.name, out[-500:]))
        stop_cycle = int(m.group(2))
        last = os.path.join(d, checkpoints(d)[-1])
        problems = verify_h5(last)
        if problems:
            fail("%s: the checkpoint %s is broken: %s" % (tag, last, "; ".join(problems)))
        if attr_cycle(last) != stop_cycle:
            fail("%s: the last checkpoint %s is at cycle %d, the run stopped at %d"
                 % (tag, last, attr_cycle(last), stop_cycle))
        r = crater_post_verify(o.bin, last)
        if r is not None and r[0] != 0:
            fail("%s: crater-post --verify %s exited %d: %s" % (tag, last, r[0], r[1]))
        # It restarts, and the restart equals an uninterrupted run to the same cycle.
        more = 3
        rs = subprocess.run([solve, last, "--steps", str(more), "-q"], stderr=subprocess.PIPE, text=True)
        if rs.returncode != 0:
            fail("%s: restarting from %s failed (%d): %s" % (tag, last, rs.returncode, rs.stderr))
        restarted = os.path.join(d, checkpoints(d)[-1])
        straight = os.path.join(work, tag + "-straight")
        os.makedirs(straight)
        ss = subprocess.run([solve, os.path.join(base, "0000.h5"), "--steps", str(stop_cycle + more),
                             "-o", straight, "-q"], stderr=subprocess.PIPE, text=True)
        if ss.returncode != 0:
            fail("%s: the uninterrupted run failed: %s" % (tag, ss.stderr))
        ref = os.path.join(straight, checkpoints(straight)[-1])
        # A stop between scheduled outputs writes a checkpoint off the schedule, which
        # output_index counts (the uninterrupted run has no such one).
        diffs = differences(ref, restarted, ignore=["/:output_index"])
        if attr_cycle(restarted) != stop_cycle + more or diffs:
            fail("%s: restart from cycle %d differs from the uninterrupted run: %s"
                 % (tag, stop_cycle, "; ".join(diffs[:10]) or "cycle %d" % attr_cycle(restarted)))
        print("%s: stopped at cycle %d with exit code 0 and checkpoint %s (verified%s); restarted to cycle %d, "
              "equal to the uninterrupted run bit for bit"
              % (sig.name, stop_cycle, os.path.basename(last), "" if r is None else ", crater-post --verify ok",
                 stop_cycle + more))
    return 0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--scene", required=True)
    ap.add_argument("--kills", type=int, default=24)
    ap.add_argument("--seed", type=int, default=None)
    ap.add_argument("mode", choices=["sigkill", "sigterm"])
    o = ap.parse_args()
    if o.seed is None:
        o.seed = int(os.environ.get("CRATER_KILL_SEED", time.time_ns() % 1000000))
    print("seed %d (rerun with --seed %d or CRATER_KILL_SEED=%d)" % (o.seed, o.seed, o.seed))
    pre, solve = os.path.join(o.bin, "crater-pre"), os.path.join(o.bin, "crater-solve")
    work = os.path.join(o.work, o.mode)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    return run_sigkill(o, pre, solve, work) if o.mode == "sigkill" else run_sigterm(o, pre, solve, work)


if __name__ == "__main__":
    sys.exit(main())
