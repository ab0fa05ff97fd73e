#!/usr/bin/env bash
# Restart bit for bit with cracks present: the coarse spall-1d level with crack growth
# (10 cells per mm; the first crack at step 288, more after step 300), 600 steps straight
# against 300 steps, restart, 300 steps: every dataset (the crack fronts and their
# attributes, the crack log, both materials' state, the budgets) bit for bit, and the
# restarted run has cracks at its restart point and more at its end.
set -euo pipefail
bin=$1 pipe=$2 out=$3 py=$4 helpers=$5
rm -rf "$out" && mkdir -p "$out"
bash "$pipe/pre.sh" "$bin" "$out/a" 2 6 800 10 --set cracks.enabled=true --set "output={ every_steps = 150 }"
cp -r "$out/a" "$out/b"
"$bin/crater-solve" "$out/a/0000.h5" --steps 600 -q
"$bin/crater-solve" "$out/b/0000.h5" --steps 300 -q
"$bin/crater-solve" "$out/b/0002.h5" --steps 300 -q
"$py" "$helpers/same_checkpoints.py" "$out/a/0004.h5" "$out/b/0004.h5"
"$py" "$helpers/same_checkpoints.py" "$out/a/0003.h5" "$out/b/0003.h5"
"$py" - "$out/b/0002.h5" "$out/b/0004.h5" <<'PY'
import sys
import h5py
counts = []
for path in sys.argv[1:]:
    with h5py.File(path, "r") as f:
        cracks = [k for k in f["fronts"] if int(f["fronts"][k].attrs["crack"][0])]
        log = f["series/multimaterial/cracks"][...]
        counts.append((len(cracks), float(log[-1][2]) if len(log) else 0.0))
print("cracks (fronts, loops placed) at the restart point and at the end:", counts)
assert counts[0][0] >= 1, "no crack at the restart point: the test does not restart with cracks present"
assert counts[1][1] > counts[0][1], "no loop placed after the restart: the restarted part grows no crack"
PY
