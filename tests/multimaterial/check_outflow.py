#!/usr/bin/python3
"""The leaving block (leaving_block.toml): the budget log's outflow columns account for what
left through the open side. Bounds from the measured levels (planar block, 500 m/s; the
residual content + outflow - initial, relative to the initial mass, at 10 us): 40 x 20
1.29e-2 (largest over the run to 20 us: 1.70e-2), 80 x 40 7.6e-3, 160 x 80 4.1e-3: first
order, from the arrival of the leading face at the side (its markers extended beyond the
grid: an event of one cell). The steady outflow rate matches the fall of the content.
  check_outflow.py RUN_DIR"""
import glob
import os
import sys

import h5py
import numpy as np

RESIDUAL_MAX = 0.025    # measured 1.70e-2 at 40 x 20
RATE_ERROR_PCT = 0.5    # measured 0.01 % at 40 x 20
run = sys.argv[1]
rows, cols = [], None
for p in sorted(glob.glob(os.path.join(run, "[0-9][0-9][0-9][0-9].h5"))):
    with h5py.File(p, "r") as f:
        d = f["series/multimaterial/budget"]
        cols = d.attrs["columns"].decode().split(",")
        rows.append(np.asarray(d))
b = np.concatenate(rows)
ix = {c: i for i, c in enumerate(cols)}
t, M, O = b[:, 0], b[:, ix["cu_mass"]], b[:, ix["cu_outflow_mass"]]
fails = []


def need(ok, msg):
    print(("ok   " if ok else "FAIL ") + msg)
    if not ok:
        fails.append(msg)


res = (M + O - M[0]) / M[0]
need(np.max(np.abs(res)) < RESIDUAL_MAX, "mass residual: largest %.3e, at the end %.3e (bound %.3g)"
     % (np.max(np.abs(res)), res[-1], RESIDUAL_MAX))
need(M[-1] < 1e-6 * M[0], "the block has left: content %.3e of the initial" % (M[-1] / M[0]))
# Steady outflow between 6 and 12 us against the rate the content falls at.
sel = (t > 6e-6) & (t < 12e-6)
rate = np.polyfit(t[sel], O[sel], 1)[0]
expect = -np.polyfit(t[sel], M[sel], 1)[0]
need(abs(rate / expect - 1) * 100 < RATE_ERROR_PCT, "outflow rate %.5e kg/(s m) against the content's fall %.5e (%.3f %%)"
     % (rate, expect, (rate / expect - 1) * 100))
for q in ("momentum_x", "energy"):
    r = (b[-1, ix["cu_" + q]] + b[-1, ix["cu_outflow_" + q]] - b[0, ix["cu_" + q]]) / b[0, ix["cu_" + q]]
    need(abs(r) < RESIDUAL_MAX, "%s residual at the end %.3e" % (q, r))
need(np.array_equal(b[:, ix["total_outflow_mass"]], O), "total outflow = the one material's")
sys.exit(1 if fails else 0)
