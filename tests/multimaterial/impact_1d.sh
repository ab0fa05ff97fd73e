#!/usr/bin/env bash
# impact-1d at its coarse level (240 cells along z, h = 0.1 mm) through the stages, then
# check.py: crater-post's plateaus against the exact impedance match, separation, mass budget.
set -euo pipefail
bin=$1 scenes=$2 out=$3 py=$4 here=$5
rm -rf "$out" && mkdir -p "$out"
"$bin/crater-pre" "$scenes/impact-1d.toml" --set "grid.cells=[4, 240]" --set 'grid.upper[0]="0.4 mm"' \
  --set 'body.target.upper[0]="0.4 mm"' --set 'body.flyer.upper[0]="0.4 mm"' -o "$out/run" -q
"$bin/crater-solve" "$out/run/0000.h5" -q
"$bin/crater-post" "$out/run" -o "$out/post" --case impact-1d --metrics impact-1d -q --no-vtk --no-plot
"$py" "$scenes/impact_1d.py" "$out/post"
"$py" "$here/check.py" impact_1d "$out/post/summary.json"
