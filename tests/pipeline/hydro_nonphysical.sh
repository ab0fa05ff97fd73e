#!/usr/bin/env bash
# A near-vacuum right state at CFL 1 with the positivity fallback off must turn a
# pressure negative: crater-solve stops with exit 1 and a one-line message naming the
# vertex, the field and the step, and the last good checkpoint stays readable.
set -uo pipefail
bin=$1 scene=$2 out=$3
rm -rf "$out" && mkdir -p "$out"
"$bin/crater-pre" "$scene" --set body.right.density=1.0e-6 --set body.right.pressure=1.0e-7 --set solver.cfl=1.0 \
  --set scheme.alpha=0 --set scheme.positivity_fallback=false -o "$out/run" -q || exit 1
"$bin/crater-solve" "$out/run/0000.h5" -q 2> "$out/stderr"
rc=$?
fail() { echo "FAILED: $*"; cat "$out/stderr"; exit 1; }
[ $rc -eq 1 ] || fail "exit code $rc, expected 1"
[ "$(wc -l < "$out/stderr")" -eq 1 ] || fail "stderr is not one line"
grep -qE 'vertex \(i=[0-9]+, j=[0-9]+\).*: [a-z ^0-9]+ = -?[0-9.e+-]+ .* at step [0-9]+' "$out/stderr" || fail "message lacks cell, field or step"
[ "$(ls "$out"/run/*.h5 | wc -l)" -eq 1 ] || fail "a checkpoint of the failed state was written"
"$bin/crater-post" --verify "$out/run/0000.h5" -q || fail "the last good checkpoint does not verify"
echo "stopped cleanly: $(cat "$out/stderr")"
