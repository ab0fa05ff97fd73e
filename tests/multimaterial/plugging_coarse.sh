#!/usr/bin/env bash
# make plugging's case (pipelines/plugging) at a coarse level, h = 0.5 mm, 298 m/s, to its
# 200 us: pre -> solve -> post (--metrics plugging) -> the pipeline's table 6 and pictures,
# then check_plugging.py.
set -euo pipefail
bin=$1 scenes=$2 out=$3 py=$4 here=$5
pipe="$scenes/../plugging"
rm -rf "$out" && mkdir -p "$out"
bash "$pipe/pre.sh" "$bin" "$out/v298" 0.5 298 8 --set 'output.every="20 us"'
"$bin/crater-solve" "$out/v298/0000.h5" -q
"$bin/crater-post" "$out/v298" -o "$out/v298/post" --case plugging --metrics plugging -q --no-vtk --no-plot
"$py" "$pipe/plugging.py" table "$out" "$pipe/table6_paper.csv" v298 > /dev/null
"$py" "$here/check_plugging.py" "$out"
