#!/usr/bin/env bash
# The spall scene with a 3 mm plate (make spall SPALL_TARGET_MM=3) at h = 0.5 mm to 15 us: the
# glass sphere at 6 km/s perforates it; crater-post --metrics spall must say so and measure the
# hole (check_spall_perforated.py).
set -euo pipefail
exec bash "$5/spall_coarse.sh" "$1" "$2" "$3" "$4" "$5" 3 check_spall_perforated.py
