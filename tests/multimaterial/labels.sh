#!/usr/bin/env bash
# Two materials named out of alphabetical order (tests/multimaterial/two_bodies.toml)
# through the stages; check.py: crater-post's per-material masses (summary.json and
# budget.csv) are those of the right bodies.
set -euo pipefail
bin=$1 scenes=$2 out=$3 py=$4 here=$5
rm -rf "$out" && mkdir -p "$out"
"$bin/crater-pre" "$here/two_bodies.toml" -o "$out/run" -q
"$bin/crater-solve" "$out/run/0000.h5" -q
"$bin/crater-post" "$out/run" -o "$out/post" -q --no-vtk --no-plot
"$py" "$here/check.py" labels "$out/post"
# An unknown metrics family is bad input: exit 2, one line naming it.
set +e
msg=$("$bin/crater-post" "$out/run" -o "$out/bad" --metrics no-such-case -q 2>&1); rc=$?
set -e
[[ $rc == 2 && $(wc -l <<< "$msg") == 1 && $msg == *no-such-case* ]] || { echo "FAIL --metrics no-such-case: rc $rc: $msg"; exit 1; }
echo "ok   --metrics no-such-case: $msg"
