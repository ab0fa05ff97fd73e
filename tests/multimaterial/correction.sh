#!/usr/bin/env bash
# The conservation correction ([interfaces] correction = "budget") on the sliding-contact
# probe at 20 x 52 for 5 us, against the same run without it: with it, total mass and energy
# stay at their start along the way (the pairwise interface exchange cancels; what a limit
# holds back is the rest), and with friction too; without it the energy drifts by percents.
set -euo pipefail
bin=$1 scenes=$2 out=$3 py=$4 here=$5
rm -rf "$out" && mkdir -p "$out"
for c in none budget budget_mu; do
  extra=(--set "interfaces.correction=\"${c%_mu}\"")
  [ "$c" = budget_mu ] && extra+=(--set interfaces.friction=0.3)
  "$bin/crater-pre" "$scenes/../energy-probe/contact.toml" --set 'scene.end_time="5 us"' --set 'output.every="1 us"' \
    "${extra[@]}" -o "$out/$c/run" -q
  "$bin/crater-solve" "$out/$c/run/0000.h5" -q
  "$bin/crater-post" "$out/$c/run" -o "$out/$c/post" -q --no-vtk --no-plot
done
"$py" "$here/check.py" correction "$out/none/post" "$out/budget/post" "$out/budget_mu/post"
