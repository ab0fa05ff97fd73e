#!/usr/bin/python3
"""Runs one bad-input case of tests/bad_input/cases and checks crater's answer.

  run_case.py --bin DIR --work DIR --setup GOOD.toml     build the good checkpoint once
  run_case.py --bin DIR --work DIR --check-good SCENE...  the other good scenes pass --check
  run_case.py --bin DIR --work DIR CASE                  run one case

A case is a file whose leading '#' lines are headers ("# name: value"):
  CASE.toml  a broken scene, given to `crater-pre CASE.toml -o OUT`
  CASE.ckpt  '# mutate: KIND ARGS...': a copy of the good checkpoint broken that way,
             given to `crater-solve RUN/0000.h5 --steps 2`
  CASE.args  '# program: crater-pre|crater-solve|crater-post' and '# args: ...' (shell
             words; {ckpt} = a copy of the good checkpoint, {run} = the folder that holds
             it, {scene} = the good scene, {out} =
             an empty output folder, {mm_scene} and {hydro_scene} = the good
             multimaterial and hydro scenes, good_multimaterial.toml, good_hydro.toml)
Headers common to all kinds:
  # expect: REGEX   must match (re.search) the one line on stderr
  # names: TEXT     literal text the line must contain (repeatable); the scene or
                    checkpoint path is always required for .toml and .ckpt cases
  # setup: out_has_checkpoint   (.args) {out} already holds a checkpoint 0000.h5
  # setup: out_is_file          (.args) {out} is a plain file
  # within_s: SECONDS           (.args) the program answers within that wall time
  # max_rss_mb: MB              (.args) its peak resident size stays below that (it
                                refused before allocating what it was asked for)
Every case checks: exit code exactly 2 (no crash: no signal, no code >= 128), stderr is
exactly one line, and no checkpoint NNNN.h5 appears (or changes) under a final name.
"""
import argparse
import hashlib
import os
import re
import resource
import shlex
import shutil
import subprocess
import sys
import time

CKPT = re.compile(r"^[0-9]{4,}\.h5$")
TIMEOUT_S = 20


def headers(path):
    out = {}
    with open(path, encoding="utf-8", errors="replace") as f:
        for line in f:
            m = re.match(r"^#\s*([a-z_]+):\s?(.*?)\s*$", line)
            if m:
                out.setdefault(m.group(1), []).append(m.group(2))
            elif line.strip() and not line.startswith("#"):
                break
    return out


def checkpoints(folder):
    """{name: sha256 of the content (or '(not a file)')} of the NNNN.h5 entries in folder."""
    if not os.path.isdir(folder):
        return {}
    out = {}
    for n in sorted(os.listdir(folder)):
        if CKPT.match(n):
            p = os.path.join(folder, n)
            if os.path.isfile(p):
                with open(p, "rb") as f:
                    out[n] = hashlib.sha256(f.read()).hexdigest()
            else:
                out[n] = "(not a file)"
    return out


def run(cmd):
    try:
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=TIMEOUT_S)
    except subprocess.TimeoutExpired:
        return None, "", ""
    return p.returncode, p.stdout.decode(errors="replace"), p.stderr.decode(errors="replace")


# ---------- checkpoint mutations (h5py) ----------

def mutate(kind, rest, good, path):
    """Writes a broken checkpoint at `path` from `good`; returns a note for the log."""
    import h5py
    import numpy as np

    args = rest.split()

    if kind == "missing":
        return "no file at all"
    if kind == "empty":
        open(path, "wb").close()
        return "empty file"
    if kind == "text":
        with open(path, "w") as f:
            f.write(rest + "\n")
        return "a text file"
    shutil.copyfile(good, path)
    if kind == "directory":
        os.remove(path)
        os.makedirs(path)
        return "a folder, not a file"
    if kind == "truncate":
        size = os.path.getsize(path)
        keep = int(float(args[0]) * size) if "." in args[0] else int(args[0])
        with open(path, "r+b") as f:
            f.truncate(keep)
        return "truncated from %d to %d bytes" % (size, keep)
    if kind == "flip":
        # Flip bytes in the middle of the dataset's first chunk (datasets are chunked).
        name = args[0]
        with h5py.File(path, "r") as f:
            info = f[name].id.get_chunk_info(0)
        at = info.byte_offset + info.size // 2
        with open(path, "r+b") as f:
            f.seek(at)
            b = bytearray(f.read(8))
            f.seek(at)
            f.write(bytes(x ^ 0xFF for x in b))
        with h5py.File(path, "r") as f:  # the mutation must be visible to a checksum
            try:
                f[name][()]
            except OSError:
                pass
            else:
                raise SystemExit("setup: flipping bytes of %s did not break its checksum" % name)
        return "flipped 8 bytes at offset %d (chunk of %s at %d, %d bytes)" % (at, name, info.byte_offset, info.size)
    with h5py.File(path, "r+") as f:
        if kind == "schema_version":
            old = f.attrs["schema_version"]
            f.attrs["schema_version"] = np.array([int(args[0])], dtype=old.dtype)
            return "schema_version %s -> %s" % (old, args[0])
        if kind == "attr_string":  # NAME VALUE
            f.attrs[args[0]] = np.bytes_(rest.split(None, 1)[1])
            return "attribute %s rewritten" % args[0]
        if kind == "del_attr":
            del f.attrs[args[0]]
            return "attribute %s deleted" % args[0]
        if kind == "delete":
            del f[args[0]]
            return "deleted %s" % args[0]
        if kind == "unfiltered":  # same data, no Fletcher32
            data = f[args[0]][()]
            attrs = dict(f[args[0]].attrs)
            del f[args[0]]
            d = f.create_dataset(args[0], data=data, chunks=True)
            for k, v in attrs.items():
                d.attrs[k] = v
            return "rewrote %s without Fletcher32" % args[0]
        if kind == "reshape":  # one row fewer, still checksummed
            data = f[args[0]][()]
            del f[args[0]]
            f.create_dataset(args[0], data=data[:-1], chunks=True, fletcher32=True)
            return "rewrote %s with shape %s" % (args[0], data[:-1].shape)
        if kind == "grid_cells":  # NX NY in /grid only
            old = f["grid"].attrs["cells"]
            f["grid"].attrs["cells"] = np.array([int(args[0]), int(args[1])], dtype=old.dtype)
            return "/grid cells %s -> %s" % (old, args)
        if kind == "scene_replace":  # OLD|NEW in the embedded scene text
            text = f.attrs["scene"]
            text = text.decode() if isinstance(text, bytes) else str(text)
            old, new = rest.split("|")
            if old not in text:
                raise SystemExit("setup: '%s' not in the embedded scene" % old)
            f.attrs["scene"] = np.bytes_(text.replace(old, new))
            return "embedded scene: '%s' -> '%s'" % (old, new)
    raise SystemExit("unknown mutation '%s'" % kind)


# ---------- the checks ----------

def check(name, rc, err, expect, names, before, after_dir, problems):
    lines = err.splitlines()
    line = lines[0] if lines else ""
    if rc is None:
        problems.append("timed out after %d s" % TIMEOUT_S)
    elif rc < 0 or rc >= 128:
        problems.append("crashed: %s" % ("signal %d" % -rc if rc < 0 else "exit code %d" % rc))
    elif rc != 2:
        problems.append("exit code %d, expected 2" % rc)
    if len(lines) != 1 or not err.endswith("\n"):
        problems.append("stderr has %d lines, expected exactly one" % len(lines))
    for n in names:
        if n not in line:
            problems.append("the message does not name '%s'" % n)
    for e in expect:
        if not re.search(e, line):
            problems.append("the message does not match /%s/" % e)
    after = checkpoints(after_dir)
    for n in after:
        if n not in before:
            problems.append("a checkpoint appeared under a final name: %s" % os.path.join(after_dir, n))
        elif after[n] != before[n]:
            problems.append("checkpoint %s changed" % os.path.join(after_dir, n))
    for n in before:
        if n not in after:
            problems.append("checkpoint %s disappeared" % os.path.join(after_dir, n))
    print("case %s\nexit code: %s\nstderr:\n%s" % (name, rc, err if err else "(empty)\n"))
    if problems:
        print("FAILED:\n  " + "\n  ".join(problems))
        return 1
    print("ok")
    return 0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--setup")
    ap.add_argument("--check-good", nargs="+")
    ap.add_argument("case", nargs="?")
    a = ap.parse_args()
    good_dir = os.path.join(a.work, "good")
    good_ckpt = os.path.join(good_dir, "0000.h5")
    pre, solve = os.path.join(a.bin, "crater-pre"), os.path.join(a.bin, "crater-solve")
    post = os.path.join(a.bin, "crater-post")

    if a.check_good:  # the scenes the other cases break must be valid as they are
        for scene in a.check_good:
            rc, out, err = run([pre, "--check", scene])
            if rc != 0 or err:
                sys.exit("setup: crater-pre --check %s failed (exit %s): %s" % (scene, rc, err))
            print(out.strip())
        return 0

    if a.setup:  # the good scene must pass, and its checkpoint must restart
        shutil.rmtree(good_dir, ignore_errors=True)
        rc, out, err = run([pre, a.setup, "-o", good_dir, "-q"])
        if rc != 0 or not os.path.isfile(good_ckpt) or err:
            sys.exit("setup: crater-pre %s failed (exit %s): %s" % (a.setup, rc, err))
        probe = os.path.join(a.work, "good-probe")
        shutil.rmtree(probe, ignore_errors=True)
        rc, out, err = run([solve, good_ckpt, "--steps", "2", "-o", probe, "-q"])
        if rc != 0 or "0001.h5" not in checkpoints(probe) or err:
            sys.exit("setup: crater-solve on the good checkpoint failed (exit %s): %s" % (rc, err))
        shutil.copyfile(a.setup, os.path.join(good_dir, "scene.toml"))
        print("good checkpoint %s" % good_ckpt)
        return 0

    case = os.path.abspath(a.case)
    name, ext = os.path.splitext(os.path.basename(case))
    h = headers(case)
    expect, names = h.get("expect", []), list(h.get("names", []))
    if not expect:
        sys.exit("%s: no '# expect:' header" % case)
    work = os.path.join(a.work, name)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    problems = []

    if ext == ".toml":
        out = os.path.join(work, "out")
        names.insert(0, case)
        rc, _, err = run([pre, case, "-o", out])
        return check(name, rc, err, expect, names, {}, out, problems)

    if not os.path.isfile(good_ckpt):
        sys.exit("no good checkpoint %s: run the bad_input.setup_good_checkpoint test first" % good_ckpt)

    if ext == ".ckpt":
        run_dir = os.path.join(work, "run")
        os.makedirs(run_dir)
        path = os.path.join(run_dir, "0000.h5")
        kind, _, rest = h["mutate"][0].partition(" ")
        print("mutation: " + mutate(kind, rest.strip(), good_ckpt, path))
        names.insert(0, path)
        before = checkpoints(run_dir)
        rc, _, err = run([solve, path, "--steps", "2"])
        return check(name, rc, err, expect, names, before, run_dir, problems)

    if ext == ".args":
        run_dir, out = os.path.join(work, "run"), os.path.join(work, "out")
        os.makedirs(run_dir)
        ckpt = os.path.join(run_dir, "0000.h5")
        shutil.copyfile(good_ckpt, ckpt)
        scene = os.path.join(work, "scene.toml")
        shutil.copyfile(os.path.join(good_dir, "scene.toml"), scene)
        if "out_has_checkpoint" in h.get("setup", []):
            os.makedirs(out)
            shutil.copyfile(good_ckpt, os.path.join(out, "0000.h5"))
        if "out_is_file" in h.get("setup", []):
            with open(out, "w") as f:
                f.write("a file, not a folder\n")
        here = os.path.dirname(os.path.abspath(__file__))
        sub = {"{ckpt}": ckpt, "{run}": run_dir, "{scene}": scene, "{out}": out,
               "{mm_scene}": os.path.join(here, "good_multimaterial.toml"),
               "{hydro_scene}": os.path.join(here, "good_hydro.toml")}
        words = shlex.split(h["args"][0]) if h.get("args") else []
        words = [sub.get(w, w) for w in words]
        names = [sub.get(n, n) for n in names]
        prog = {"crater-pre": pre, "crater-solve": solve, "crater-post": post}[h["program"][0]]
        before_run, before_out = checkpoints(run_dir), checkpoints(out)
        t0 = time.monotonic()
        rc, _, err = run([prog] + words)
        wall = time.monotonic() - t0
        rss_mb = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024.0
        print("wall %.2f s, peak resident size %.1f MB" % (wall, rss_mb))
        for limit in h.get("within_s", []):
            if wall > float(limit):
                problems.append("answered after %.2f s, more than %s s" % (wall, limit))
        for limit in h.get("max_rss_mb", []):
            if rss_mb > float(limit):
                problems.append("peak resident size %.1f MB, more than %s MB" % (rss_mb, limit))
        r1 = check(name, rc, err, expect, names, before_out, out, problems)
        # crater-solve writes beside its checkpoint by default: nothing new there either.
        for n in checkpoints(run_dir):
            if n not in before_run:
                print("FAILED: a checkpoint appeared under a final name: %s" % os.path.join(run_dir, n))
                r1 = 1
        return r1

    sys.exit("%s: unknown case kind '%s'" % (case, ext))


if __name__ == "__main__":
    sys.exit(main())
