#!/usr/bin/env bash
# 40 steps straight against 20 steps, restart, 20 steps: the CE/SE state (vertex U, U_x,
# U_y of every component) must come out bit for bit the same.
set -euo pipefail
bin=$1 scene=$2 out=$3 py=$4 here=$5
rm -rf "$out" && mkdir -p "$out"
# [output] replaced as a whole: every_steps instead of every.
"$bin/crater-pre" "$scene" --set "output={ every_steps = 20 }" -o "$out/a" -q
cp -r "$out/a" "$out/b"
"$bin/crater-solve" "$out/a/0000.h5" --steps 40 -q
"$bin/crater-solve" "$out/b/0000.h5" --steps 20 -q
"$bin/crater-solve" "$out/b/0001.h5" --steps 20 -q
"$py" "$here/same_checkpoints.py" "$out/a/0002.h5" "$out/b/0002.h5"
"$py" "$here/same_checkpoints.py" "$out/a/0001.h5" "$out/b/0001.h5"
