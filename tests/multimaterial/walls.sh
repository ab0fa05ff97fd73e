#!/usr/bin/env bash
# A block stopped by a wall: the budget's wall columns hold the impulse (check_walls.py).
set -euo pipefail
bin=$1 scenes=$2 out=$3 py=$4 here=$5
rm -rf "$out" && mkdir -p "$out"
"$bin/crater-pre" "$here/wall_block.toml" -o "$out/run" -q
"$bin/crater-solve" "$out/run/0000.h5" -q
"$bin/crater-post" "$out/run" -o "$out/post" -q --no-vtk --no-plot
"$py" "$here/check_walls.py" "$out/post"
