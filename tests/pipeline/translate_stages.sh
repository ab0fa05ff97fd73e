#!/usr/bin/env bash
# Runs the translate scene at 40^2 stage by stage into OUT.
set -euo pipefail
bin=$1 scene=$2 out=$3
rm -rf "$out"
mkdir -p "$out/run"
# The level is an override; crater-pre prints the overrides it applied.
"$bin/crater-pre" --check "$scene" --set "grid.cells=[40, 40]" > "$out/check.txt"
grep -qxF 'crater-pre: --set grid.cells=[40, 40]' "$out/check.txt" || { echo "FAILED: the override is not printed"; cat "$out/check.txt"; exit 1; }
"$bin/crater-pre" "$scene" --set "grid.cells=[40, 40]" -o "$out/run" -q
# Stop half way, then resume from the checkpoint it left: the pipeline's restart path.
"$bin/crater-solve" "$out/run/0000.h5" --until 0.45 -q
last=$(ls "$out"/run/[0-9]*.h5 | sort | tail -n 1)
"$bin/crater-solve" "$last" -q
"$bin/crater-post" "$out/run" -o "$out/post" --case translate -q
