#!/usr/bin/env bash
# A block leaving the grid through an open side: the budget's outflow columns account for
# it, and a restart from the middle of the exit continues the totals bit for bit.
set -euo pipefail
bin=$1 scenes=$2 out=$3 py=$4 here=$5
rm -rf "$out" && mkdir -p "$out"
"$bin/crater-pre" "$here/leaving_block.toml" -o "$out/run" -q
"$bin/crater-solve" "$out/run/0000.h5" -q
"$py" "$here/check_outflow.py" "$out/run"
"$bin/crater-solve" "$out/run/0002.h5" -o "$out/restart" -q
"$py" "$here/../pipeline/same_checkpoints.py" "$out/run/0004.h5" "$out/restart/0004.h5"
