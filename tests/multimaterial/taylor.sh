#!/usr/bin/env bash
# The Taylor cylinder (case A) at a coarse level (20 x 52 cells, h = 0.5 mm) through the
# stages, crater-post measuring (--metrics taylor); check.py: comes to rest, final shape,
# mass budget.
set -euo pipefail
bin=$1 scenes=$2 out=$3 py=$4 here=$5
rm -rf "$out" && mkdir -p "$out"
"$bin/crater-pre" "$scenes/taylor.toml" --set "grid.cells=[20, 52]" -o "$out/run" -q
"$bin/crater-solve" "$out/run/0000.h5" -q
"$bin/crater-post" "$out/run" -o "$out/taylor" --case taylor --metrics taylor --reference "$scenes/taylor-A.toml" -q --no-plot
"$py" "$scenes/taylor.py" "$out/taylor"
"$py" "$here/check.py" taylor "$out/taylor/summary.json"
