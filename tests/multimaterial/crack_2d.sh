#!/usr/bin/env bash
# make crack-2d's coarsest level (10 cells per mm, pipelines/crack-2d) through the stages
# to 3 us as the pipeline (the spall crack nucleates at 1.03 us), checkpoints every 0.5 us, then the
# pipeline's script and check_crack_2d.py. CELLS_PER_MM and END (optional) run another
# level or end time (crack_2d_fine.sh).
#   crack_2d.sh BIN SCENES OUT PYTHON HERE [CELLS_PER_MM [END]]
set -euo pipefail
bin=$1 scenes=$2 out=$3 py=$4 here=$5 cpm=${6:-10} end=${7:-3 us}
pipe="$scenes/../crack-2d"
rm -rf "$out" && mkdir -p "$out"
bash "$pipe/pre.sh" "$bin" "$out/c$cpm" "$cpm" --set "scene.end_time=\"$end\"" --set 'output.every="0.5 us"' > /dev/null
"$bin/crater-solve" "$out/c$cpm/0000.h5" -q
"$bin/crater-post" "$out/c$cpm" -o "$out/c$cpm/post" --case crack-2d -q --no-plot
"$py" "$pipe/crack_2d.py" --mirror-x0 "$out" "$cpm" > /dev/null
"$py" "$here/check_crack_2d.py" "$out/summary.json"
