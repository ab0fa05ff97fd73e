#!/usr/bin/env bash
# make crack-2d's coarsest level (10 cells per mm, pipelines/crack-2d) through the stages
# to 3 us as the pipeline (the spall crack nucleates at 1.03 us), checkpoints every 0.5 us, then the
# pipeline's script and check_crack_2d.py.
set -euo pipefail
bin=$1 scenes=$2 out=$3 py=$4 here=$5
pipe="$scenes/../crack-2d"
rm -rf "$out" && mkdir -p "$out"
bash "$pipe/pre.sh" "$bin" "$out/c10" 10 --set 'scene.end_time="3 us"' --set 'output.every="0.5 us"' > /dev/null
"$bin/crater-solve" "$out/c10/0000.h5" -q
"$bin/crater-post" "$out/c10" -o "$out/c10/post" --case crack-2d -q --no-plot
"$py" "$pipe/crack_2d.py" --mirror-x0 "$out" 10 > /dev/null
"$py" "$here/check_crack_2d.py" "$out/summary.json"
