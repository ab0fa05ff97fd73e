#!/usr/bin/env bash
# impact-1d at its coarse level (240 cells along z, h = 0.1 mm) through the stages, then
# check.py: plateaus against crater-impact-exact, separation, mass budget.
set -euo pipefail
bin=$1 scenes=$2 out=$3 py=$4 here=$5
rm -rf "$out" && mkdir -p "$out"
"$bin/crater-pre" "$scenes/impact-1d.toml" --set "grid.cells=[4, 240]" --set 'grid.upper[0]="0.4 mm"' \
  --set 'body.target.upper[0]="0.4 mm"' --set 'body.flyer.upper[0]="0.4 mm"' -o "$out/run" -q
"$bin/crater-solve" "$out/run/0000.h5" -q
"$bin/crater-impact-exact" "$scenes/impact-1d.toml" > "$out/exact.json"
"$py" "$scenes/impact_1d.py" --exact "$out/exact.json" --out "$out/post" "$out/run"
"$py" "$here/check.py" impact_1d "$out/post/summary.json"
