#!/usr/bin/env python3
"""Runs `swbench blood --json --quick --validation` and checks every line it prints."""
import json
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from swbench_quick import quick_json_lines  # noqa: E402

KEYS = {"grid", "precision", "rounding", "dt", "steps", "wet_fraction", "threshold", "ms_per_step",
        "mass_drift_rel", "min_value", "l1_vs_reference", "max_abs_error", "equals_cpu_model"}


def main() -> int:
    lines = quick_json_lines(sys.argv[1], "blood")
    if lines is None:
        return 1
    precisions, roundings, mirrored = set(), set(), 0
    for line in lines:
        row = json.loads(line)
        if set(row) != KEYS:
            print(f"keys {sorted(row)} differ from {sorted(KEYS)}")
            return 1
        precisions.add(row["precision"])
        if not (row["ms_per_step"] > 0 and row["steps"] > 0 and row["dt"] > 0):
            print(f"no time measured: {line}")
            return 1
        if row["min_value"] is None or row["min_value"] < 0:
            print(f"negative or NaN amount: {line}")
            return 1
        if row["precision"] == "fixed32" and row["mass_drift_rel"] != 0:
            print(f"fixed point must conserve mass exactly: {line}")
            return 1
        if (row["precision"] == "fixed32") != (row["rounding"] in ("nearest", "hashed")):
            print(f"fixed32 rows name their rounding, float rows none: {line}")
            return 1
        roundings.add(row["rounding"])
        if row["equals_cpu_model"] is False:
            print(f"the GPU field differs from the CPU mirror: {line}")
            return 1
        mirrored += row["equals_cpu_model"] is True
        if row["max_abs_error"] is None or not 0 <= row["max_abs_error"] < 1:
            print(f"the largest texel error is missing or absurd: {line}")
            return 1
        # Half floats keep 11 significant bits: their field is ~1e-3 off the reference.
        limit = 1e-2 if row["precision"] == "fp16" else 1e-4
        if row["l1_vs_reference"] is None or not math.isfinite(row["l1_vs_reference"]) or row["l1_vs_reference"] > limit:
            print(f"far from the double reference: {line}")
            return 1
    if not {"fixed32", "fp32"} <= precisions <= {"fixed32", "fp32", "fp16"}:
        print(f"expected fixed32 and fp32 rows (and fp16 where the device has 16-bit storage), got {precisions}")
        return 1
    if not {"nearest", "hashed"} <= roundings or mirrored == 0:
        print(f"expected fixed32 rows in both roundings, checked against the CPU mirror; got {roundings}, {mirrored} checked")
        return 1
    print(f"{len(lines)} settings checked")
    return 0


if __name__ == "__main__":
    sys.exit(main())
