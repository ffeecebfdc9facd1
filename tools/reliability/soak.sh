#!/usr/bin/env bash
# The soak: the game played headless with seeded random input for many frames, and what
# grew between the end of the warm-up (a tenth of the frames) and the end.
#
#   tools/reliability/soak.sh [FRAMES [SEED]]     (default 100000 frames, seed 1)
#
# Runs at 320x240 with the Khronos validation layer; prints the summary's figures and
# exits non-zero on a crash, a validation message, or growth above 1% of resident or
# device memory. The summary is left in $SW_SOAK_OUT (default build/soak).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../../ci/env.sh"
frames="${1:-100000}"
seed="${2:-1}"
out="${SW_SOAK_OUT:-$SW_BUILD/soak}"
mkdir -p "$out"
summary="$out/soak-$seed-$frames.json"
start=$(date +%s)
SW_VALIDATION=1 "$SW_BUILD/game/sweetwater" --headless --random-input "$seed" --frames "$frames" \
  --width 320 --height 240 --tier ps2.0 --summary "$summary"
echo "soak: $frames frames in $(( $(date +%s) - start )) s"
python3 - "$summary" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
g = s["growth"]
print(f"  restarts {s['restarts']} (deaths {s['deaths']}, exits {s['completions']}), pauses {s['pauses']}, "
      f"switches {s['switches']}")
print(f"  resident     {s['warm']['rss_mib']:.1f} -> {s['end']['rss_mib']:.1f} MiB ({g['rss']:+.2%})")
print(f"  device used  {s['warm']['device_used_mib']:.1f} -> {s['end']['device_used_mib']:.1f} MiB ({g['device_used']:+.2%}), "
      f"reserved {s['warm']['device_reserved_mib']:.1f} -> {s['end']['device_reserved_mib']:.1f} MiB")
print(f"  live allocations {s['warm']['live_allocations']} -> {s['end']['live_allocations']}; "
      f"particles in use at most {s['pools']['particles_in_use_high_water']} of {s['pools']['particle_capacity']}")
print(f"  validation messages {s['validation_messages']}")
bad = [name for name, value in (("resident", g["rss"]), ("device used", g["device_used"])) if value > 0.01]
if s["validation_messages"] or bad:
    print(f"soak: FAILED ({', '.join(bad) or 'validation'})")
    sys.exit(1)
PY
