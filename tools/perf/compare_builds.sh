#!/usr/bin/env bash
# Times the headless demo (1280x720) with two builds of sweetwater, alternating runs of
# the one and the other at each tier, so drift on a shared machine falls on both alike.
# Prints each run, then per tier each build's median ms per frame and new/old.
# Usage: tools/perf/compare_builds.sh OLD_BUILD_DIR NEW_BUILD_DIR [RUNS_PER_BUILD]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
old=${1:?usage: compare_builds.sh OLD_BUILD_DIR NEW_BUILD_DIR [RUNS]}
new=${2:?usage: compare_builds.sh OLD_BUILD_DIR NEW_BUILD_DIR [RUNS]}
runs=${3:-3}
source "$root/ci/env.sh"
for build in "$old" "$new"; do
  [ -x "$build/game/sweetwater" ] || { echo "compare_builds: no $build/game/sweetwater" >&2; exit 2; }
done
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for tier in ps1.1 ps2.0 ps3.0; do
  for run in $(seq "$runs"); do
    for which in old new; do
      build=$old; [ "$which" = new ] && build=$new
      # Each build keeps its own shader and pipeline caches, warmed by its first run.
      SW_CACHE_DIR="$out/cache-$which" "$build/game/sweetwater" --headless --tier "$tier" --width 1280 --height 720 \
        --summary "$out/$tier-$which-$run.json" >/dev/null
      python3 -c "import json,sys; s=json.load(open(sys.argv[1])); print(f'{sys.argv[2]:6} {sys.argv[3]:3} run {sys.argv[4]}: {s[\"ms_per_frame\"]:.2f} ms/frame, state {s[\"state_hash\"]}')" \
        "$out/$tier-$which-$run.json" "$tier" "$which" "$run"
    done
  done
done
python3 - "$out" "$runs" <<'PY'
import json, statistics, sys
out, runs = sys.argv[1], int(sys.argv[2])
print("| tier | old median ms/frame | new median ms/frame | new / old | state hashes |")
print("|---|---|---|---|---|")
for tier in ("ps1.1", "ps2.0", "ps3.0"):
    ms = {w: [json.load(open(f"{out}/{tier}-{w}-{r}.json"))["ms_per_frame"] for r in range(1, runs + 1)] for w in ("old", "new")}
    hashes = {json.load(open(f"{out}/{tier}-{w}-{r}.json"))["state_hash"] for w in ("old", "new") for r in range(1, runs + 1)}
    o, n = statistics.median(ms["old"]), statistics.median(ms["new"])
    print(f"| {tier} | {o:.2f} | {n:.2f} | {n / o:.3f} | {'one: ' + hashes.pop() if len(hashes) == 1 else 'DIFFER'} |")
PY
