#!/usr/bin/env bash
# make crack-2d's 20 cells per mm level to 2.5 us, checkpoints every 0.5 us: past 1.96 us,
# where a join that filled a fragment of the target as void stopped the run on a
# non-physical state (pipelines/crack-2d/README.md); then the pipeline's script and
# check_crack_2d.py on the level.
set -euo pipefail
bin=$1 scenes=$2 out=$3 py=$4 here=$5
pipe="$scenes/../crack-2d"
rm -rf "$out" && mkdir -p "$out"
bash "$pipe/pre.sh" "$bin" "$out/c20" 20 --set 'scene.end_time="2.5 us"' --set 'output.every="0.5 us"' > /dev/null
"$bin/crater-solve" "$out/c20/0000.h5" -q
"$bin/crater-post" "$out/c20" -o "$out/c20/post" --case crack-2d -q --no-plot
"$py" "$pipe/crack_2d.py" --mirror-x0 "$out" 20 > /dev/null
"$py" "$here/check_crack_2d.py" "$out/summary.json"
