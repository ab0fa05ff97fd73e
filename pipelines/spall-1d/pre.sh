#!/usr/bin/env bash
# A spall-1d level's initial checkpoint: crater-pre on spall-1d.toml with the geometry,
# speed, resolution and end time set from the plate thicknesses.
#   pre.sh BIN OUT FLYER_MM TARGET_MM SPEED_M_S CELLS_PER_MM [crater-pre args ...]
# Along z: 3 mm of void below the target's rear face (the spalled layer flies into it),
# the target, the flyer, 1 mm of void above; the grid's length rounded up to whole cells.
# A strip 4 cells wide. End time 0.4 us per mm of (target + 2 flyer) (4 us for 2 on 6):
# the releases meet at about (target + flyer) / c_L and the rear face records the spall
# signal and a few reverberations of the spalled layer after it.
set -euo pipefail
bin=$1 out=$2 flyer=$3 target=$4 speed=$5 cpm=$6
shift 6
read -r zt0 zt1 zf1 nz zmax width tend < <(awk -v f="$flyer" -v t="$target" -v c="$cpm" 'BEGIN {
  zt0 = 3.0; zt1 = zt0 + t; zf1 = zt1 + f; n = int((zf1 + 1.0) * c + 0.999999);
  printf "%.9g %.9g %.9g %d %.9g %.9g %.9g\n", zt0, zt1, zf1, n, n / c, 4.0 / c, 0.4 * (t + 2 * f) }')
mm() { printf '"%s mm"' "$1"; }
exec "$bin/crater-pre" "$(dirname "$0")/spall-1d.toml" -o "$out" --force -q \
  --set "scene.end_time=\"$tend us\"" --set "grid.cells=[4, $nz]" \
  --set "grid.upper=[$(mm "$width"), $(mm "$zmax")]" \
  --set "body.target.lower=[0.0, $(mm "$zt0")]" --set "body.target.upper=[$(mm "$width"), $(mm "$zt1")]" \
  --set "body.flyer.lower=[0.0, $(mm "$zt1")]" --set "body.flyer.upper=[$(mm "$width"), $(mm "$zf1")]" \
  --set "body.flyer.velocity=[0.0, \"-$speed m/s\"]" "$@"
