#!/usr/bin/env bash
# The soak: the game played headless with seeded random input for many frames, and what
# grew between the end of the warm-up (a tenth of the frames) and the end.
#
#   tools/reliability/soak.sh [FRAMES [SEED]]     (default 100000 frames, seed 1)
#
# Runs at 320x240 with the Khronos validation layer (SW_SOAK_VALIDATION=0: without it, to
# see the resident set without the layer's own state); prints the summary's figures and
# exits non-zero on a crash, a validation message, or growth above 1% of resident or
# device memory. The summary is left in $SW_SOAK_OUT (default build/soak).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../../ci/env.sh"
frames="${1:-100000}"
seed="${2:-1}"
out="${SW_SOAK_OUT:-$SW_BUILD/soak}"
mkdir -p "$out"
validation="${SW_SOAK_VALIDATION:-1}"
summary="$out/soak-$seed-$frames$([ "$validation" = 1 ] || echo -novalidation).json"
start=$(date +%s)
SW_VALIDATION="$validation" "$SW_BUILD/game/sweetwater" --headless --random-input "$seed" --frames "$frames" \
  --width 320 --height 240 --tier ps2.0 --summary "$summary"
echo "soak: $frames frames in $(( $(date +%s) - start )) s"
python3 "$here/soak_report.py" "$summary"
