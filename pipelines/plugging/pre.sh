#!/usr/bin/env bash
# A plugging run's initial checkpoint: crater-pre on plugging.toml (a grid of 40 x 119 mm) at
# cell size H_MM (mm, taken as 1 / round(1 / H) mm: 0.33 -> 1/3 mm), impact speed SPEED_M_S
# and plate thickness PLATE_MM (its struck face stays at z = 38 mm, the projectile 0.5 mm
# above it; at most 30 mm). The end time is 200 us at 298 m/s and grows as 1 / speed below
# it: the slower the impact, the later the plug leaves and the projectile settles. The
# environment's RADIUS_MM (default 40) moves the grid's and the plate's outer radius (the
# study of README.md).
#   [RADIUS_MM=R] pre.sh BIN OUT H_MM SPEED_M_S PLATE_MM [crater-pre args ...]
set -euo pipefail
bin=$1 out=$2 h=$3 speed=$4 plate=$5 radius=${RADIUS_MM:-40}
shift 5
awk -v t="$plate" -v v="$speed" -v h="$h" -v r="$radius" 'BEGIN { exit !(t > 0 && t <= 30 && v > 0 && h > 0 && r > 10 && r == int(r)) }' || {
  echo "pipelines/plugging/pre.sh: plate $plate mm, speed $speed m/s, cell $h mm, radius $radius mm: the plate must be in (0, 30] mm (the grid holds 30 mm below its struck face), the speed and the cell positive, the radius a whole number of mm above the projectile's 10" >&2
  exit 2
}
cpm=$(awk -v h="$h" 'BEGIN { c = int(1.0 / h + 0.5); if (c < 1) c = 1; print c }')
low=$(awk -v t="$plate" 'BEGIN { printf "%.9g", 38.0 - t }')
end=$(awk -v v="$speed" 'BEGIN { e = 200.0 * 298.0 / v; if (e < 200.0) e = 200.0; printf "%.0f", e }')
exec "$bin/crater-pre" "$(dirname "$0")/plugging.toml" -o "$out" --force -q --set "grid.cells=[$((radius * cpm)), $((119 * cpm))]" \
  --set "grid.upper=[\"$radius mm\", \"119 mm\"]" --set "body.target.upper=[\"$radius mm\", \"38 mm\"]" \
  --set "body.projectile.velocity=[0.0, \"-$speed m/s\"]" --set "body.target.lower=[0.0, \"$low mm\"]" \
  --set "scene.end_time=\"$end us\"" "$@"
