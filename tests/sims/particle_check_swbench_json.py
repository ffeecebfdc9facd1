#!/usr/bin/env python3
"""Runs `swbench particles --json --quick --validation` and checks every line it prints."""
import json
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from swbench_quick import quick_json_lines  # noqa: E402

KEYS = {"count", "emitters", "steps", "ms_per_step", "analytic_error_mm", "drag_rel_spread",
        "bandwidth_fraction", "copy_gb_per_s"}
# The acceptance figures of issue 6 (docs/sims.md, "Particles").
MAX_ANALYTIC_ERROR_MM = 0.1
MAX_DRAG_REL_SPREAD = 1e-4
LIVE_EMITTERS = 150


def fail(message: str) -> int:
    print(message)
    return 1


def main() -> int:
    lines = quick_json_lines(sys.argv[1], "particles")
    if lines is None:
        return 1
    scenes = 0
    for line in lines:
        row = json.loads(line)
        if set(row) != KEYS:
            return fail(f"keys {sorted(row)} differ from {sorted(KEYS)}")
        if not (row["count"] > 0 and row["steps"] > 0 and row["ms_per_step"] > 0):
            return fail(f"nothing alive or no time measured: {line}")
        fraction = row["bandwidth_fraction"]
        if fraction is None or not (0 < fraction and math.isfinite(fraction)):
            return fail(f"no bandwidth figure: {line}")
        if row["emitters"] == 1:
            if row["analytic_error_mm"] is None or row["analytic_error_mm"] > MAX_ANALYTIC_ERROR_MM:
                return fail(f"off the analytic path: {line}")
            if row["drag_rel_spread"] is None or row["drag_rel_spread"] > MAX_DRAG_REL_SPREAD:
                return fail(f"drag depends on the frame rate: {line}")
        elif row["emitters"] == LIVE_EMITTERS:
            scenes += 1
    if scenes == 0:
        return fail(f"no row with {LIVE_EMITTERS} live emitters")
    print(f"{len(lines)} settings checked")
    return 0


if __name__ == "__main__":
    sys.exit(main())
