#!/usr/bin/env bash
# A copper block translating through void (free surfaces all round) at 500 m/s.
set -euo pipefail
bin=$1 scenes=$2 out=$3 py=$4 here=$5
rm -rf "$out" && mkdir -p "$out"
"$bin/crater-pre" "$scenes/block.toml" -o "$out/run" -q
"$bin/crater-solve" "$out/run/0000.h5" -q
"$bin/crater-post" "$out/run" -o "$out/post" -q --no-vtk --no-plot
"$py" "$here/check.py" block "$out"
