#!/usr/bin/env python3
"""The Khronos glTF-Validator's test corpus through our loader and renderer.

    validator_corpus.py CORPUS [--check GLTF_CHECK] [--sweetwater SWEETWATER] [--json FILE]

CORPUS is the `test` folder of a glTF-Validator checkout (github.com/KhronosGroup/
glTF-Validator): every .gltf and .glb beside its expected `.report.json`. It is not
shipped here (it is the validator's, and CI has no network); fetch it and point at it.

For each file the validator reports without errors:
- `gltf-check` (the loader alone; build it with ASan to check memory too) must load it,
  or refuse it naming an extension it requires that we refuse;
- `sweetwater view --headless` must render it at every tier with no validation message,
  or refuse it the same way.
For each file with errors, both must either load it or refuse it with an error naming
the file; a crash, a sanitizer report or a timeout fails. Prints one line per failure and
a summary; exits 1 on any failure.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

TIERS = ["ps1.1", "ps2.0", "ps3.0"]
TIMEOUT = 60
REFUSED_EXTENSION = "is required and"


def expected_errors(path):
    with open(path + ".report.json") as f:
        return json.load(f).get("issues", {}).get("numErrors", 0)


def run(command):
    try:
        result = subprocess.run(command, capture_output=True, text=True, timeout=TIMEOUT)
    except subprocess.TimeoutExpired:
        return None, "timed out"
    return result.returncode, result.stdout + result.stderr


def judge(path, valid, code, output):
    """None when the outcome is acceptable, else why not."""
    if code is None:
        return output
    if code < 0 or code >= 128 or "AddressSanitizer" in output or "runtime error:" in output:
        return f"crashed (exit {code}): {output.strip()[-400:]}"
    if code == 0:
        return None
    message = next((line for line in output.splitlines() if line.startswith("error:")), "")
    if os.path.basename(path) not in message:
        return f"exit {code} without an error naming the file: {output.strip()[-400:]}"
    if valid and REFUSED_EXTENSION not in message:
        return f"valid per the validator, but refused: {message}"
    return None


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("corpus")
    parser.add_argument("--check", help="gltf-check, the loader alone")
    parser.add_argument("--sweetwater", help="sweetwater, to render each file at every tier")
    parser.add_argument("--json", help="write every outcome here")
    options = parser.parse_args()
    files = []
    for folder, _, names in os.walk(options.corpus):
        for name in names:
            path = os.path.join(folder, name)
            if name.endswith((".gltf", ".glb")) and os.path.exists(path + ".report.json"):
                files.append(path)
    files.sort()
    if not files:
        sys.exit(f"no .gltf or .glb with a .report.json under {options.corpus}")
    failures, outcomes = [], []
    counts = {"valid": 0, "valid_loaded": 0, "valid_refused": 0, "invalid": 0, "invalid_loaded": 0,
              "invalid_refused": 0, "renders": 0}
    with tempfile.TemporaryDirectory(prefix="sw-corpus-") as work:
        for path in files:
            valid = expected_errors(path) == 0
            kind = "valid" if valid else "invalid"
            counts[kind] += 1
            outcome = {"file": os.path.relpath(path, options.corpus), "valid": valid}
            if options.check:
                code, output = run([options.check, path])
                problem = judge(path, valid, code, output)
                outcome["loads"] = code == 0
                outcome["message"] = next((l for l in output.splitlines() if l.startswith("error:")), "") if output else ""
                if problem:
                    failures.append(f"{outcome['file']}: gltf-check: {problem}")
                else:
                    counts[f"{kind}_{'loaded' if code == 0 else 'refused'}"] += 1
            if options.sweetwater and (not options.check or outcome.get("loads")):
                for tier in TIERS:
                    summary = os.path.join(work, "summary.json")
                    code, output = run([options.sweetwater, "view", path, "--headless", "--validation", "--tier", tier,
                                        "--width", "64", "--height", "48", "--frames", "1", "--summary", summary])
                    problem = judge(path, valid, code, output)
                    if problem is None and code == 0:
                        with open(summary) as f:
                            messages = json.load(f).get("validation_messages", 0)
                        if messages:
                            problem = f"{messages} validation messages"
                        else:
                            counts["renders"] += 1
                    if problem:
                        failures.append(f"{outcome['file']}: view --tier {tier}: {problem}")
            outcomes.append(outcome)
    for failure in failures:
        print("FAIL:", failure)
    print(f"{len(files)} files: {counts['valid']} valid ({counts['valid_loaded']} load, {counts['valid_refused']} "
          f"refused for an extension they require), {counts['invalid']} with errors ({counts['invalid_loaded']} load "
          f"anyway, {counts['invalid_refused']} refused by name); {counts['renders']} renders with the validation "
          f"layer on; {len(failures)} failures")
    if options.json:
        with open(options.json, "w") as f:
            json.dump({"counts": counts, "failures": failures, "outcomes": outcomes}, f, indent=1)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
