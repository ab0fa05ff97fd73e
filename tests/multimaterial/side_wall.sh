#!/usr/bin/env bash
# The sliding-contact probe (pipelines/energy-probe/contact.toml) at 20 x 52 for 5 us: a
# copper tube at rest reaches the outer wall; its face on the wall must stay there (the
# level set must not turn it into an interface), and the mass of both bodies stays put.
set -euo pipefail
bin=$1 scenes=$2 out=$3 py=$4 here=$5
rm -rf "$out" && mkdir -p "$out"
"$bin/crater-pre" "$scenes/../energy-probe/contact.toml" --set 'scene.end_time="5 us"' --set 'output.every="2.5 us"' \
  -o "$out/run" -q
"$bin/crater-solve" "$out/run/0000.h5" -q
"$bin/crater-post" "$out/run" -o "$out/post" -q --no-vtk --no-plot
"$py" "$here/check.py" side_wall "$out"
