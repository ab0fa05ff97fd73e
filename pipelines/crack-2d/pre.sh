#!/usr/bin/env bash
# A crack-2d level's initial checkpoint: crater-pre on crack-2d.toml at CELLS_PER_MM
# (the grid is 7.5 x 6 mm).
#   pre.sh BIN OUT CELLS_PER_MM [crater-pre args ...]
set -euo pipefail
bin=$1 out=$2 cpm=$3
shift 3
nx=$(awk -v c="$cpm" 'BEGIN { printf "%d", 7.5 * c + 0.5 }')
ny=$(awk -v c="$cpm" 'BEGIN { printf "%d", 6.0 * c + 0.5 }')
exec "$bin/crater-pre" "$(dirname "$0")/crack-2d.toml" -o "$out" --force -q --set "grid.cells=[$nx, $ny]" "$@"
