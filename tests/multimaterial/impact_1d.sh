#!/usr/bin/env bash
# impact-1d at its coarse level (240 cells along z, h = 0.1 mm) through the stages, then
# check.py: crater-post's plateaus against the exact impedance match, separation, mass budget.
set -euo pipefail
bin=$1 scenes=$2 out=$3 py=$4 here=$5
rm -rf "$out" && mkdir -p "$out"
sed -e 's/0\.2 mm/0.4 mm/g' -e 's/^cells = .*/cells = [4, 240]/' "$scenes/impact-1d.toml" > "$out/scene.toml"
"$bin/crater-pre" "$out/scene.toml" -o "$out/run" -q
"$bin/crater-solve" "$out/run/0000.h5" -q
"$bin/crater-post" "$out/run" -o "$out/post" --case impact-1d --metrics impact-1d -q --no-vtk --no-plot
"$py" "$scenes/impact_1d.py" "$out/post"
"$py" "$here/check.py" impact_1d "$out/post/summary.json"
