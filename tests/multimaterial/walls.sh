#!/usr/bin/env bash
# A block stopped by a wall: the budget's wall columns hold the impulse (check_walls.py); a
# box of walls full of moving copper: mass and energy closed to round-off (check_closed_box.py).
set -euo pipefail
bin=$1 scenes=$2 out=$3 py=$4 here=$5
rm -rf "$out" && mkdir -p "$out"
"$bin/crater-pre" "$here/wall_block.toml" -o "$out/run" -q
"$bin/crater-solve" "$out/run/0000.h5" -q
"$bin/crater-post" "$out/run" -o "$out/post" -q --no-vtk --no-plot
"$py" "$here/check_walls.py" "$out/post"
# The same copper filling a box of walls: mass and energy to round-off.
"$bin/crater-pre" "$here/wall_block.toml" -o "$out/box" -q --set 'body.block.lower=[0.0, 0.0]' \
  --set 'body.block.upper=["20 mm", "10 mm"]' --set boundary.x_high=wall --set boundary.y_low=wall --set boundary.y_high=wall
"$bin/crater-solve" "$out/box/0000.h5" -q
"$bin/crater-post" "$out/box" -o "$out/box_post" -q --no-vtk --no-plot
"$py" "$here/check_closed_box.py" "$out/box_post"
