#!/usr/bin/env bash
# make spall's case (pipelines/spall) at a coarse level, h = 0.5 mm, to its 15 us: pre ->
# solve -> post (--metrics spall) -> the pipeline's table and pictures, then the check
# (check_spall.py; spall_perforated.sh gives a 3 mm plate and its own check).
#   spall_coarse.sh BIN SCENES OUT PY HERE [PLATE_MM CHECK]
set -euo pipefail
bin=$1 scenes=$2 out=$3 py=$4 here=$5 plate=${6:-12.5} check=${7:-check_spall.py}
pipe="$scenes/../spall"
rm -rf "$out" && mkdir -p "$out"
bash "$pipe/pre.sh" "$bin" "$out/h0.5" 0.5 6.0 "$plate" --set 'output.every="5 us"' 2> /dev/null
"$bin/crater-solve" "$out/h0.5/0000.h5" -q
"$bin/crater-post" "$out/h0.5" -o "$out/post" --case spall --metrics spall --no-vtk --no-plot > "$out/post.txt"
# The level's progress line gives the budgets' residuals, not the bodies' area loss.
grep -q "budget error (what left counted): mass .* %, energy" "$out/post.txt" ||
  { echo "FAIL: crater-post's level line has no budget error: $(cat "$out/post.txt")"; exit 1; }
"$py" "$pipe/spall.py" "$out/post" "$pipe/table4_paper.csv" > /dev/null
"$py" "$here/$check" "$out/post"
