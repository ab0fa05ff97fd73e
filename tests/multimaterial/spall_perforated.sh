#!/usr/bin/env bash
# The spall scene with a 3 mm plate (make spall SPALL_TARGET_MM=3) at h = 0.5 mm to 15 us: the
# glass sphere at 6 km/s perforates it; crater-post --metrics spall must say so and measure the
# hole (check_spall_perforated.py).
set -euo pipefail
bin=$1 scenes=$2 out=$3 py=$4 here=$5
pipe="$scenes/../spall"
rm -rf "$out" && mkdir -p "$out"
bash "$pipe/pre.sh" "$bin" "$out/h0.5" 0.5 6.0 3 --set 'output.every="5 us"' 2> /dev/null
"$bin/crater-solve" "$out/h0.5/0000.h5" -q
"$bin/crater-post" "$out/h0.5" -o "$out/post" --case spall --metrics spall -q --no-vtk --no-plot
"$py" "$pipe/spall.py" "$out/post" "$pipe/table4_paper.csv" > /dev/null
"$py" "$here/check_spall_perforated.py" "$out/post"
