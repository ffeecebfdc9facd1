#!/usr/bin/env python3
"""Runs `swbench sort --json --quick --validation` and checks every line it prints."""
import json
import subprocess
import sys

KEYS = {"capacity", "alive", "ms_per_sort", "dispatches", "dispatches_run", "ordered"}


def main() -> int:
    run = subprocess.run([sys.argv[1], "sort", "--json", "--quick", "--validation"],
                         capture_output=True, text=True, timeout=110)
    if run.returncode != 0:
        print(run.stdout, run.stderr, sep="\n")
        print(f"swbench exited with {run.returncode}")
        return 1
    rows = [json.loads(line) for line in run.stdout.splitlines() if line.strip()]
    if not rows:
        print("swbench printed nothing")
        return 1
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
