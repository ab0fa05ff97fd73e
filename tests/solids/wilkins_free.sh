#!/bin/bash
# The coarse free-face Wilkins level (240 cells along z) through the stages, measured by
# the pipeline's own script: BIN SCENE WORK PYTHON SCRIPT_DIR CHECK.
set -euo pipefail
BIN=$1 SCENE=$2 WORK=$3 PY=$4 SCRIPTS=$5 CHECK=$6
rm -rf "$WORK" && mkdir -p "$WORK/n240"
"$BIN/crater-pre" "$SCENE" --set "grid.cells=[4, 240]" --set 'grid.upper[0]="0.4 mm"' \
  --set 'body.target.upper[0]="0.4 mm"' --set 'body.flyer.upper[0]="0.4 mm"' -o "$WORK/n240" --force -q
"$BIN/crater-solve" "$WORK/n240/0000.h5" -q
"$BIN/crater-impact-exact" "$SCENE" > "$WORK/exact.json"
"$BIN/crater-solids-verify" wilkins --cells 125 --json "$WORK/piston.json" > /dev/null
"$PY" "$SCRIPTS/wilkins_free.py" --exact "$WORK/exact.json" --piston "$WORK/piston.json" \
  --out "$WORK/out" "$WORK/n240" > /dev/null
"$PY" "$CHECK" "$WORK/out/summary.json"
