#!/usr/bin/env bash
# Friction between materials: the sliding-contact probe (pipelines/energy-probe/contact.toml)
# at 40 x 104 for 10 us, frictionless and with Coulomb friction mu = 0.3. Only the contact
# can push the tube along the axis: frictionless it must stay nearly still, with friction
# the rod must drag it.
set -euo pipefail
bin=$1 scenes=$2 out=$3 py=$4 here=$5
rm -rf "$out" && mkdir -p "$out"
for mu in 0 0.3; do
  "$bin/crater-pre" "$scenes/../energy-probe/contact.toml" --set 'scene.end_time="10 us"' --set 'output.every="5 us"' \
    --set "grid.cells=[40, 104]" --set "interfaces.friction=$mu" -o "$out/mu$mu/run" -q
  "$bin/crater-solve" "$out/mu$mu/run/0000.h5" -q
  "$bin/crater-post" "$out/mu$mu/run" -o "$out/mu$mu/post" -q --no-vtk --no-plot
done
"$py" "$here/check.py" friction "$out/mu0/post" "$out/mu0.3/post"
