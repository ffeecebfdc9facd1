#!/usr/bin/env python3
"""Runs `swbench sort --json --quick --validation` and checks every line it prints."""
import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from swbench_quick import quick_json_lines  # noqa: E402

KEYS = {"capacity", "alive", "ms_per_sort", "dispatches", "dispatches_run", "ordered"}


def main() -> int:
    lines = quick_json_lines(sys.argv[1], "sort")
    if lines is None:
        return 1
    rows = [json.loads(line) for line in lines]
    for row in rows:
        problems = []
        if set(row) != KEYS:
            problems.append(f"keys {sorted(row)} differ from {sorted(KEYS)}")
        elif not row["ordered"]:
            problems.append("the sorted keys came back out of order")
        elif not (row["ms_per_sort"] > 0 and 0 < row["dispatches_run"] <= row["dispatches"]):
            problems.append("no time, or more dispatches run than recorded")
        if problems:
            print(f"{row}: {'; '.join(problems)}")
            return 1
    # Few alive in a big pool: the indirect network skips the steps between blocks.
    small = min(rows, key=lambda row: row["alive"])
    if small["dispatches_run"] != 1:
        print(f"{small}: a sort of fewer than a block must run one dispatch")
        return 1
    print(f"{len(rows)} settings checked")
    return 0


if __name__ == "__main__":
    sys.exit(main())
