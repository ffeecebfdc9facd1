#!/usr/bin/env bash
# Times the headless demo (1280x720) with two builds of sweetwater, alternating runs of
# the one and the other at each tier, so drift on a shared machine falls on both alike.
# Prints each run, then per tier each build's median ms per frame, new/old (of the medians,
# and the median of each pair's ratio), and whether the difference is within the spread of
# the builds' own runs.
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
# The noise: how far one build's own runs spread (slowest over fastest). A difference
# between the medians smaller than the wider of the two spreads is within noise.
# The paired ratio: each new run over the old run just before it, whose drift it shares.
print("| tier | old median ms/frame (runs) | new median ms/frame (runs) | new / old | paired new / old (median) | noise | verdict | state hashes |")
print("|---|---|---|---|---|---|---|---|")
for tier in ("ps1.1", "ps2.0", "ps3.0"):
    ms = {w: [json.load(open(f"{out}/{tier}-{w}-{r}.json"))["ms_per_frame"] for r in range(1, runs + 1)] for w in ("old", "new")}
    hashes = {json.load(open(f"{out}/{tier}-{w}-{r}.json"))["state_hash"] for w in ("old", "new") for r in range(1, runs + 1)}
    o, n = statistics.median(ms["old"]), statistics.median(ms["new"])
    paired = statistics.median(b / a for a, b in zip(ms["old"], ms["new"]))
    spread = max(max(v) / min(v) - 1.0 for v in ms.values())
    verdict = "within noise" if abs(n / o - 1.0) <= spread else ("faster" if n < o else "SLOWER")
    runs_of = lambda w: ", ".join(f"{v:.1f}" for v in ms[w])
    print(f"| {tier} | {o:.2f} ({runs_of('old')}) | {n:.2f} ({runs_of('new')}) | {n / o:.3f} | {paired:.3f} | ±{spread * 100:.0f}% | {verdict} | "
          f"{'one: ' + hashes.pop() if len(hashes) == 1 else 'DIFFER'} |")
PY
