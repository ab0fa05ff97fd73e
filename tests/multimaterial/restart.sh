#!/usr/bin/env bash
# 40 steps straight against 20 steps, restart, 20 steps on the coarse impact-1d scene: every
# dataset (both materials' U, U_x, U_y, the budget log, level sets, fronts) bit for bit.
set -euo pipefail
bin=$1 scenes=$2 out=$3 py=$4 pipe=$5
rm -rf "$out" && mkdir -p "$out"
# [output] replaced as a whole: every_steps instead of every.
"$bin/crater-pre" "$scenes/impact-1d.toml" --set "grid.cells=[4, 240]" --set 'grid.upper[0]="0.4 mm"' \
  --set 'body.target.upper[0]="0.4 mm"' --set 'body.flyer.upper[0]="0.4 mm"' \
  --set "output={ every_steps = 20 }" -o "$out/a" -q
cp -r "$out/a" "$out/b"
"$bin/crater-solve" "$out/a/0000.h5" --steps 40 -q
"$bin/crater-solve" "$out/b/0000.h5" --steps 20 -q
"$bin/crater-solve" "$out/b/0001.h5" --steps 20 -q
"$py" "$pipe/same_checkpoints.py" "$out/a/0002.h5" "$out/b/0002.h5"
"$py" "$pipe/same_checkpoints.py" "$out/a/0001.h5" "$out/b/0001.h5"
