#!/usr/bin/env bash
# The soak in a window under Xvfb: the same seeded random play as soak.sh, with resizes
# (96 to 639 pixels a side) and minimises (the window unmapped for 5 to 44 frames) among
# the inputs, and what grew between the end of the warm-up and the end.
#
#   tools/reliability/window_soak.sh [FRAMES [SEED]]     (default 4000 frames, seed 3)
#
# Starts at 320x240 with the Khronos validation layer; exits non-zero on a crash, a
# validation message, no resize or minimise played, or growth above 1% of device memory.
# The summary is left in $SW_SOAK_OUT (default build/soak).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../../ci/env.sh"
frames="${1:-4000}"
seed="${2:-3}"
out="${SW_SOAK_OUT:-$SW_BUILD/soak}"
mkdir -p "$out"
summary="$out/window-soak-$seed-$frames.json"
command -v xvfb-run >/dev/null || { echo "window_soak: xvfb-run is missing (Debian: xvfb)"; exit 1; }
start=$(date +%s)
SW_VALIDATION=1 xvfb-run -a -s "-screen 0 1280x1024x24" "$SW_BUILD/game/sweetwater" --random-input "$seed" \
  --frames "$frames" --width 320 --height 240 --tier ps2.0 --summary "$summary"
echo "window soak: $frames frames in $(( $(date +%s) - start )) s"
python3 "$here/soak_report.py" "$summary" --window
