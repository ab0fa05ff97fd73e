"""Reading multimaterial checkpoints in the tests (h5py): an independent look at the fronts
and the grid, beside what crater-post reports."""
import glob
import os

import h5py
import numpy as np


def checkpoints(run_dir):
    return sorted(glob.glob(os.path.join(run_dir, "[0-9][0-9][0-9][0-9].h5")))


def grid(path):
    with h5py.File(path, "r") as f:
        g = f["grid"].attrs
        return {k: np.ravel(g[k]) for k in g.keys()}


def fronts(path):
    out = {}
    with h5py.File(path, "r") as f:
        for name in f["fronts"].keys():
            g = f["fronts/" + name]
            out[name] = (np.asarray(g["x"]), np.asarray(g["y"]))
    return out


def time(path):
    with h5py.File(path, "r") as f:
        return float(np.ravel(f.attrs["time"])[0])
