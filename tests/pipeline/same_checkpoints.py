#!/usr/bin/python3
"""Two checkpoints of a CE/SE run are the same bit for bit (tests/checkpoint_diff.py: every
group, dataset and attribute, next_output_time among them), and they hold solver state."""
import os
import sys

import h5py

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from checkpoint_diff import count_objects, differences  # noqa: E402

a, b = sys.argv[1:3]
with h5py.File(a, "r") as f:
    assert "fields/materials" in f, "no solver state in the checkpoint %s" % a
    cycle = int(f.attrs["cycle"][0])
diffs = differences(a, b)
if diffs:
    sys.exit("FAILED: %s and %s differ:\n  %s" % (a, b, "\n  ".join(diffs[:30])))
groups, datasets, attributes = count_objects(a)
print(f"identical: {groups} groups, {datasets} datasets, {attributes} attributes, cycle {cycle}")
