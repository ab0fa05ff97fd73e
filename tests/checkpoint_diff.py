#!/usr/bin/python3
"""Whether two checkpoints are the same, bit for bit: the one comparison every restart test
uses (restart/, kill/, pipeline/same_checkpoints.py and the scripts that call it).

Equal means: the same groups and datasets everywhere in the file (grid, fields, fronts and
whatever a later schema adds); every attribute of every object equal in name, dtype, shape
and bytes (the root's cycle, time, dt, output_index, next_output_time, scene text and
producer; each group's and each dataset's own); every dataset equal in dtype, shape, bytes
and storage filters (chunks, Fletcher32, compression).

  checkpoint_diff.py A.h5 B.h5 [--ignore /:output_index ...]
      prints the differences and exits 1, or prints one line and exits 0.

An ignored attribute is named OBJECT:ATTRIBUTE, e.g. "/:output_index" for the root's.
"""
import argparse
import sys

import h5py
import numpy as np

# What a checkpoint's root must carry for a comparison to mean anything.
REQUIRED_ROOT = ("cycle", "time", "dt", "output_index", "next_output_time")


def _objects(f):
    """Every group and dataset below the root, by path ("/" first)."""
    out = {"/": f}
    f.visititems(lambda name, obj: out.__setitem__("/" + name, obj))
    return out


def _show(value):
    v = np.asarray(value)
    # Floats in their shortest round-trip form, so that one ulp shows.
    text = np.array2string(v, precision=17, floatmode="unique") if v.dtype.kind == "f" else repr(value)
    return text if len(text) <= 80 else text[:77] + "..."


def _attributes(x, y, where, ignore, diffs):
    kx, ky = set(x.attrs.keys()), set(y.attrs.keys())
    for k in sorted(kx ^ ky):
        diffs.append("%s: attribute %s is in %s only" % (where, k, "A" if k in kx else "B"))
    for k in sorted(kx & ky):
        if "%s:%s" % (where, k) in ignore:
            continue
        u, v = np.asarray(x.attrs[k]), np.asarray(y.attrs[k])
        if u.dtype != v.dtype or u.shape != v.shape or u.tobytes() != v.tobytes():
            diffs.append("%s: attribute %s: %s != %s" % (where, k, _show(x.attrs[k]), _show(y.attrs[k])))


def _storage(d):
    return (d.chunks, d.fletcher32, d.compression, d.compression_opts, d.shuffle, d.scaleoffset)


def _datasets(x, y, where, diffs):
    if _storage(x) != _storage(y):
        diffs.append("%s: storage (chunks, fletcher32, compression, ...) %s != %s" % (where, _storage(x), _storage(y)))
    u, v = x[()], y[()]
    if u.dtype != v.dtype or u.shape != v.shape:
        diffs.append("%s: %s%s != %s%s" % (where, u.dtype, u.shape, v.dtype, v.shape))
    elif u.tobytes() != v.tobytes():
        width = u.dtype.itemsize
        bad = np.flatnonzero(np.frombuffer(u.tobytes(), np.uint8) != np.frombuffer(v.tobytes(), np.uint8)) // width
        bad = np.unique(bad)
        i = int(bad[0])
        diffs.append("%s: %d of %d values differ, first at %d: %r != %r"
                     % (where, len(bad), u.size, i, u.ravel()[i], v.ravel()[i]))


def differences(path_a, path_b, ignore=()):
    """Differences between two checkpoints, one line each; empty: the same bit for bit."""
    ignore = set(ignore)
    diffs = []
    with h5py.File(path_a, "r") as a, h5py.File(path_b, "r") as b:
        for k in REQUIRED_ROOT:
            for name, f in (("A", a), ("B", b)):
                if k not in f.attrs:
                    diffs.append("/: root attribute %s is missing in %s" % (k, name))
        oa, ob = _objects(a), _objects(b)
        for name in sorted(set(oa) ^ set(ob)):
            diffs.append("%s is in %s only" % (name, "A" if name in oa else "B"))
        for name in sorted(set(oa) & set(ob)):
            x, y = oa[name], ob[name]
            if isinstance(x, h5py.Dataset) != isinstance(y, h5py.Dataset):
                diffs.append("%s: a dataset in one file, a group in the other" % name)
                continue
            _attributes(x, y, name, ignore, diffs)
            if isinstance(x, h5py.Dataset):
                _datasets(x, y, name, diffs)
    return diffs


def count_objects(path):
    """(groups, datasets, attributes) in a checkpoint: what a comparison covered."""
    groups = datasets = attributes = 0
    with h5py.File(path, "r") as f:
        for obj in _objects(f).values():
            attributes += len(obj.attrs)
            if isinstance(obj, h5py.Dataset):
                datasets += 1
            else:
                groups += 1
    return groups, datasets, attributes


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("a")
    ap.add_argument("b")
    ap.add_argument("--ignore", action="append", default=[], metavar="OBJECT:ATTRIBUTE")
    o = ap.parse_args()
    diffs = differences(o.a, o.b, o.ignore)
    if diffs:
        print("FAILED: %s and %s differ:\n  %s" % (o.a, o.b, "\n  ".join(diffs[:30])))
        return 1
    g, d, n = count_objects(o.a)
    print("identical: %d groups, %d datasets, %d attributes" % (g, d, n))
    return 0


if __name__ == "__main__":
    sys.exit(main())
