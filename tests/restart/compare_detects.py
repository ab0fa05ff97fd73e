#!/usr/bin/python3
"""The restart comparison can fail: copies of a checkpoint, each with one real difference
(a root attribute such as next_output_time one ulp off, a group attribute, a dataset
attribute, one value of a dataset one ulp off, an attribute added, a dataset removed),
must each be reported by tests/checkpoint_diff.py, naming the object, and make
pipeline/same_checkpoints.py exit non-zero; an unchanged copy must compare equal.

  compare_detects.py --bin DIR --work DIR --scene SCENE.toml
"""
import argparse
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, ".."))
from checkpoint_diff import differences  # noqa: E402


def one_ulp_up(value):
    v = np.array(value, dtype=np.float64)
    return np.nextafter(v, np.inf)


def first_field(f, prefer="fields/"):
    names = []
    f["fields"].visititems(lambda n, o: names.append("fields/" + n) if isinstance(o, h5py.Dataset) else None)
    return sorted(names, key=lambda n: (not n.startswith(prefer), n))[0]


def perturb_root_time(f):
    f.attrs.modify("next_output_time", one_ulp_up(f.attrs["next_output_time"]))
    return "/: attribute next_output_time"


def perturb_group_attribute(f):
    f["grid"].attrs.modify("lower", one_ulp_up(f["grid"].attrs["lower"]))
    return "/grid: attribute lower"


def perturb_dataset_attribute(f):
    name = first_field(f)
    f[name].attrs.modify("location", np.bytes_(b"cell" if f[name].attrs["location"] == b"node" else b"node"))
    return "/%s: attribute location" % name


def perturb_value(f):
    name = first_field(f, prefer="fields/materials/")
    d = f[name]
    v = d[()]
    flat = v.reshape(-1)
    flat[len(flat) // 2] = np.nextafter(flat[len(flat) // 2], np.inf)
    d[...] = v
    return "/%s: 1 of %d values differ" % (name, v.size)


def add_attribute(f):
    f["fields"].attrs["extra"] = 1.0
    return "/fields: attribute extra is in B only"


def remove_dataset(f):
    name = first_field(f)
    del f[name]
    return "/%s is in A only" % name


CASES = (perturb_root_time, perturb_group_attribute, perturb_dataset_attribute, perturb_value,
         add_attribute, remove_dataset)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--scene", required=True)
    o = ap.parse_args()
    work = os.path.join(o.work, "compare_detects")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    p = subprocess.run([os.path.join(o.bin, "crater-pre"), o.scene, "-o", work, "-q"], stderr=subprocess.PIPE, text=True)
    if p.returncode != 0:
        sys.exit("FAILED: crater-pre: %s" % p.stderr)
    original = os.path.join(work, "0000.h5")
    same_script = os.path.join(HERE, "..", "pipeline", "same_checkpoints.py")
    failed = 0

    copy = os.path.join(work, "copy.h5")
    shutil.copyfile(original, copy)
    diffs = differences(original, copy)
    if diffs:
        print("FAILED: an unchanged copy differs: %s" % diffs)
        failed += 1
    if subprocess.run([sys.executable, same_script, original, copy], stdout=subprocess.DEVNULL).returncode != 0:
        print("FAILED: same_checkpoints.py rejects an unchanged copy")
        failed += 1

    for case in CASES:
        changed = os.path.join(work, case.__name__ + ".h5")
        shutil.copyfile(original, changed)
        with h5py.File(changed, "r+") as f:
            expected = case(f)
        diffs = differences(original, changed)
        found = [d for d in diffs if d.startswith(expected)]
        cli = subprocess.run([sys.executable, same_script, original, changed], stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL).returncode
        if not found or cli == 0:
            print("FAILED: %s: expected a line starting '%s', got %s; same_checkpoints.py exit %d"
                  % (case.__name__, expected, diffs, cli))
            failed += 1
        else:
            print("ok: %s: %s (same_checkpoints.py exit %d)" % (case.__name__, found[0], cli))
    print("FAILED: %d case(s)" % failed if failed else "every difference was reported")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
