#!/usr/bin/env bash
# The figures of docs/performance.md and docs/quality.md on this machine's Vulkan GPU, in
# one call, headless, for the day a machine with a GPU is at hand: the demo at each tier
# against the floor (tools/perf/performance_report.sh), the tier matrix at 1280x720 with
# FLIP and GPU time per configuration and the time-error front (tools/quality). Writes
# OUT/performance.md, OUT/quality.md and OUT/quality/, never docs/, so the lavapipe
# figures stay as they are; prints the wall time it took (the goal: under 5 minutes).
# Refuses a CPU device (lavapipe): its figures are docs/'s already.
# Usage: tools/perf/gpu_report.sh [OUT]   (default build/gpu-report)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
source "$root/ci/env.sh"
out=${1:-$SW_BUILD/gpu-report}
start=$(date +%s)
[ -x "$SW_BUILD/game/sweetwater" ] && [ -x "$SW_BUILD/tools/tier_matrix/tier-matrix" ] || "$root/ci/build"
python3 -c "import flip_evaluator, numpy, PIL, matplotlib" 2>/dev/null ||
  python3 -m pip install --quiet flip-evaluator numpy pillow matplotlib
device=$("$SW_BUILD/game/sweetwater" view "$root/assets/scenes/courtyard.gltf" --headless --width 64 --height 64 |
  sed -n 's/.* on \(.*\), 1 frame.*/\1/p')
case "$device" in
  *llvmpipe*|*lavapipe*|*SwiftShader*|"")
    echo "gpu_report: the Vulkan device here is '${device:-unknown}', a CPU rasteriser; docs/ has its figures" >&2
    exit 1 ;;
esac
echo "gpu_report: measuring on $device"
mkdir -p "$out"
SW_DOCS_DIR="$out" "$root/tools/perf/performance_report.sh" "$SW_BUILD"
"$SW_BUILD/tools/tier_matrix/tier-matrix" --out "$out/matrix" --width 1280 --height 720 --frames 12 --render-scales 0.5 >/dev/null
python3 "$root/tools/quality/quality_report.py" "$out/matrix" "$out" "tools/perf/gpu_report.sh" >/dev/null
echo "gpu_report: wrote $out/performance.md and $out/quality.md in $(( $(date +%s) - start )) s"
