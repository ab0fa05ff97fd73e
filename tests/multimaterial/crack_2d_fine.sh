#!/usr/bin/env bash
# make crack-2d's 20 cells per mm level to 2.5 us, checkpoints every 0.5 us: past 1.96 us,
# where a join that filled a fragment of the target as void stopped the run on a
# non-physical state (pipelines/crack-2d/README.md). The same stages and checks as
# crack_2d.sh.
exec bash "$(dirname "$0")/crack_2d.sh" "$@" 20 "2.5 us"
