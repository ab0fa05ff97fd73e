#!/bin/bash
# The coarse free-face Wilkins level (240 cells along z) through the stages, measured by
# crater-post (--metrics wilkins-free) and drawn by the pipeline's script: BIN SCENE WORK
# PYTHON SCRIPT_DIR CHECK.
set -euo pipefail
BIN=$1 SCENE=$2 WORK=$3 PY=$4 SCRIPTS=$5 CHECK=$6
rm -rf "$WORK" && mkdir -p "$WORK/n240"
"$BIN/crater-pre" "$SCENE" --set "grid.cells=[4, 240]" --set 'grid.upper[0]="0.4 mm"' \
  --set 'body.target.upper[0]="0.4 mm"' --set 'body.flyer.upper[0]="0.4 mm"' -o "$WORK/n240" --force -q
"$BIN/crater-solve" "$WORK/n240/0000.h5" -q
"$BIN/crater-solids-verify" wilkins --cells 125 --json "$WORK/piston.json" > /dev/null
"$BIN/crater-post" "$WORK/n240" -o "$WORK/out" --case wilkins --metrics wilkins-free \
  --reference "$SCRIPTS/wilkins-free-notes.toml" -q --no-vtk --no-plot
"$PY" "$SCRIPTS/wilkins_free.py" --piston "$WORK/piston.json" "$WORK/out" > /dev/null
"$PY" "$CHECK" "$WORK/out/summary.json"
