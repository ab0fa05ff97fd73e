"""Reading multimaterial checkpoints (h5py): fields, fronts, the per-step budget log."""
import glob
import json
import os

import h5py
import numpy as np


def checkpoints(run_dir):
    return sorted(glob.glob(os.path.join(run_dir, "[0-9][0-9][0-9][0-9].h5")))


def grid_of(f):
    g = f["grid"].attrs
    return {k: g[k] for k in g.keys()}


def budget_rows(path):
    """The budget rows a checkpoint holds: those since the previous checkpoint."""
    with h5py.File(path, "r") as f:
        return np.asarray(f["series/multimaterial/budget"])


def budget_series(run_dir):
    """Every step's budget row of a run (concatenated over its checkpoints, t = 0 first)."""
    parts = [budget_rows(p) for p in checkpoints(run_dir)]
    parts = [p for p in parts if p.size]
    out = np.concatenate(parts)
    # A restarted run may repeat rows: keep the last of each cycle, in cycle order.
    _, idx = np.unique(out[:, 1][::-1], return_index=True)
    keep = len(out) - 1 - idx
    return out[np.sort(keep)]


def materials(path):
    with h5py.File(path, "r") as f:
        return sorted(f["fields/materials"].keys())


def budget_columns(path):
    """The budget log's column names, as the checkpoint stores them (materials in scene order)."""
    with h5py.File(path, "r") as f:
        return f["series/multimaterial/budget"].attrs["columns"].decode().split(",")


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
