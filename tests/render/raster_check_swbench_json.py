#!/usr/bin/env python3
"""Runs `swbench raster --json --quick --validation` and checks every line it prints."""
import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from swbench_quick import quick_json_lines  # noqa: E402

KEYS = {"probe", "width", "height", "ms_per_pass", "timestamp_ms_per_pass", "ns_per_pixel", "fragments"}
PROBES = {"constant", "constant-added", "texture-1", "texture-1-unorm", "texture-4", "shadow-compare-1", "point-light-1",
          "frame-bilinear-1", "frame-nearest-1", "frame-bilinear-4", "frame-nearest-4", "frame-nearest-4-unorm",
          "frame-bilinear-4-unorm"}


def main() -> int:
    lines = quick_json_lines(sys.argv[1], "raster")
    if lines is None:
        return 1
    rows = [json.loads(line) for line in lines]
    if {row.get("probe") for row in rows} != PROBES:
        print(f"probes {sorted(row.get('probe') for row in rows)} differ from {sorted(PROBES)}")
        return 1
    for row in rows:
        pixels = row["width"] * row["height"]
        problems = []
        if set(row) != KEYS:
            problems.append(f"keys {sorted(row)} differ from {sorted(KEYS)}")
        elif not row["ms_per_pass"] > 0:
            problems.append("no time")
        # One triangle over the target: every pixel shaded once, give or take the 4x4
        # blocks along its edges that a device may count whole (-1: not counted).
        elif row["fragments"] != -1 and not pixels <= row["fragments"] <= pixels * 1.25:
            problems.append(f"{row['fragments']} fragments for {pixels} pixels")
        if problems:
            print(f"{row}: {'; '.join(problems)}")
            return 1
    print(f"{len(rows)} probes checked")
    return 0


if __name__ == "__main__":
    sys.exit(main())
