#!/bin/bash
# spall-1d at its coarse level (10 cells per mm, h = 0.1 mm; checkpoints every 0.04 us
# instead of 0.02 us, half the files) through the stages, with the target's voids and
# without, and with crack growth: crater-post --metrics spall-1d, the pipeline's script, then
# check_spall_1d.py and check_spall_1d_cracks.py (the scab). Arguments: BIN PIPELINE_DIR WORK PYTHON CHECK.
set -euo pipefail
BIN=$1 PIPE=$2 WORK=$3 PY=$4 CHECK=$5
rm -rf "$WORK" && mkdir -p "$WORK"
every=(--set 'output.every="0.04 us"')
bash "$PIPE/pre.sh" "$BIN" "$WORK/voids/c10" 2 6 800 10 "${every[@]}"
bash "$PIPE/pre.sh" "$BIN" "$WORK/no-damage/c10" 2 6 800 10 "${every[@]}" \
  --set materials.al_target.damage.enabled=false
bash "$PIPE/pre.sh" "$BIN" "$WORK/cracks/c10" 2 6 800 10 "${every[@]}" --set cracks.enabled=true
"$BIN/crater-solve" "$WORK/voids/c10/0000.h5" -q
"$BIN/crater-solve" "$WORK/no-damage/c10/0000.h5" -q
"$BIN/crater-solve" "$WORK/cracks/c10/0000.h5" -q
"$BIN/crater-post" "$WORK/no-damage/c10" -o "$WORK/out/no-damage" --case spall-1d-no-damage --metrics spall-1d \
  -q --no-vtk --no-plot
"$BIN/crater-post" "$WORK/voids/c10" -o "$WORK/out" --case spall-1d --metrics spall-1d -q --no-vtk --no-plot
"$BIN/crater-post" "$WORK/cracks/c10" -o "$WORK/out/cracks" --case spall-1d-cracks --metrics spall-1d -q --no-plot
"$PY" "$PIPE/spall_1d.py" "$WORK/out" > /dev/null
"$PY" "$CHECK" "$WORK/out" "$WORK/voids/c10/0000.h5" "$WORK/no-damage/c10/0000.h5"
"$PY" "$(dirname "$CHECK")/check_spall_1d_cracks.py" "$WORK/out"
