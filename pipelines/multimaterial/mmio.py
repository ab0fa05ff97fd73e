"""Reading multimaterial checkpoints (h5py) for the free-face Wilkins script, the last one
still measuring in Python: fields, fronts, headers. The budgets are crater-post's."""
import glob
import json
import os

import h5py
import numpy as np


def checkpoints(run_dir):
    return sorted(glob.glob(os.path.join(run_dir, "[0-9][0-9][0-9][0-9].h5")))


def fronts(path):
    out = {}
    with h5py.File(path, "r") as f:
        for name in f["fronts"].keys():
            g = f["fronts/" + name]
            out[name] = (np.asarray(g["x"]), np.asarray(g["y"]), dict(g.attrs))
    return out


def header(path):
    with h5py.File(path, "r") as f:
        return {k: f.attrs[k] for k in f.attrs.keys()}


def field(path, name, ghost=None):
    """An interior node field (ny+1, nx+1) of a checkpoint, e.g. 'materials/cu/rho'."""
    with h5py.File(path, "r") as f:
        a = np.asarray(f["fields/" + name])
        g = int(np.ravel(f["grid"].attrs["ghost"])[0]) if ghost is None else ghost
    return a[g:a.shape[0] - g, g:a.shape[1] - g]


def solve_log(run_dir):
    """Steps and wall seconds of a run, summed over its crater-solve segments."""
    steps, wall = 0, 0.0
    path = os.path.join(run_dir, "solve_log.jsonl")
    if os.path.exists(path):
        for line in open(path):
            j = json.loads(line)
            steps += j["steps"]
            wall += j["wall_s"]
    return steps, wall
