#!/usr/bin/env python3
"""Writes the measured part of docs/reliability.md: the soaks' figures, the injected faults'
outcomes and the table of every bad input, each from a run made now.

    python3 tools/reliability/make_doc.py [--build build] [--frames 100000]
                                           [--soak SUMMARY ...] [--window-soak SUMMARY]

It runs tools/reliability/soak.sh twice (FRAMES headless, with the validation layer and
without it: the layer's own state grows, so the resident set is judged without it),
tools/reliability/window_soak.sh (under Xvfb), each fault test, and
tests/cli/bad_inputs.py with every row's test; --soak (repeatable) and --window-soak reuse
summaries those scripts wrote instead (a 100,000-frame soak takes about an hour on
lavapipe, more with the layer). Everything above the
marker line in docs/reliability.md is kept; below it is rewritten. With matplotlib it
also plots the headless soak's memory against frames (docs/reliability_soak.png).
"""
import argparse
import json
import os
import pathlib
import platform
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent.parent
DOC = ROOT / "docs" / "reliability.md"
MARKER = "<!-- everything below is written by tools/reliability/make_doc.py -->"

# The faults the tests inject: (fault, what happens, the test, what it did without the handling).
FAULTS = [
    ("a SPIR-V cache entry damaged: a byte flipped in the magic, the key's size, the key, the word count, the first, a "
     "middle or the last word, or the checksum; cut short; emptied; another entry's file",
     "the FNV-1a checksum over the whole entry (or its size, key or magic) catches it; one warning naming the file; "
     "compiled again and rewritten; the same words",
     "tests/compiler/sw_compiler_tests:SpirvCache.DamageAnywhereInAnEntryIsCaughtAndRecompiled", "the damaged words reach the driver"),
    ("the pipeline cache file damaged: a byte flipped in our header (its magic, the device UUID), the driver's blob or "
     "the checksum; cut short; emptied",
     "never handed to the driver: one warning naming the file, an empty cache, rewritten at exit",
     "tests/vk/sw_vk_tests:PipelineCache.ADamagedFileIsNeverHandedToTheDriver", "the driver is given damaged data"),
    ("the settings folder full (a 32 KiB tmpfs filled to ENOSPC)",
     "the save fails with the file and \"No space left on device\"; the old file byte-identical; no temporary left; "
     "the windowed game says \"settings not saved\" and plays on",
     "tests/frontend/sw_frontend_tests:SettingsFaults.AFullDiskFailsTheSaveWithItsReasonAndKeepsTheOldFile",
     "the truncated file replaces the old one"),
    ("the settings folder read-only (the tmpfs remounted read-only)", "the same, with \"Read-only file system\"",
     "tests/frontend/sw_frontend_tests:SettingsFaults.AReadOnlyFolderFailsTheSaveWithItsReasonAndKeepsTheOldFile", "—"),
    ("the disk full while recording a replay (a 32 KiB tmpfs)",
     "the recording stops with one message naming the file; what was flushed stays whole and replays",
     "tests/game/sw_game_sim_tests:ReplayRecorderFaults.AFullDiskEndsTheRecordingAtItsLastWholeFlush",
     "a line cut in half at the end of the file"),
    ("SIGKILL while recording a replay (three moments)",
     "the file holds every step up to the last flush (at least once a second), ends at a line's end, and plays to "
     "the `# state` hash recorded with that flush",
     "tests/game/sw_game_sim_tests:ReplayRecorder.AKillAtAnyMomentLeavesAReplayOfEveryFlushedStep",
     "with no periodic flush the file holds the header only"),
    ("SIGKILL of the windowed game while recording (under Xvfb)", "the same, replayed headless by the command line",
     "ctest:cli.window-record", "—"),
    ("a shader missing or not compiling at run time (SW_SOURCE_ROOT pointing at a copy)",
     "one error naming the file and line, exit 1, in the viewer and the game", "ctest:cli.bad-inputs", "—"),
    ("a resource larger than what is left of its device heap (three buffers of 3/8 of the heap)",
     "refused before the driver is asked: DeviceMemoryError naming the resource, its size, the heap's size and what "
     "this program holds of it; an out-of-memory result from the driver gets the same message",
     "tests/vk/sw_vk_tests:Allocator.AResourceThatDoesNotFitTheHeapIsRefusedByName",
     "the driver is asked (lavapipe overcommits and may fail only when the memory is touched)"),
    ("device memory exhausted from the command line: the level under --device-memory 16, a model with a 1024² "
     "texture under --device-memory 4",
     "exit 1 with one line naming what did not fit, its size and the heap's limit; no driver abort, no validation "
     "message", "ctest:cli.bad-inputs", "—"),
    ("a blood texel filled past its capacity", "inflows capped at a quarter of the room left: no wrap, mass exact",
     "tests/sims/sw_sims_tests:*TexelsFilledToTheCapacityNeverWrap*", "amounts wrap"),
]


def run_test(build: pathlib.Path, test: str) -> tuple[bool, float]:
    kind, _, name = test.partition(":")
    start = time.monotonic()
    if kind == "ctest":
        command = ["ctest", "--test-dir", str(build), "-R", f"^{name}$"]
    else:
        command = [str(build / kind), f"--gtest_filter={name}"]
    done = subprocess.run(command, capture_output=True, text=True)
    return done.returncode == 0, time.monotonic() - start


def cite(test: str) -> str:
    kind, _, name = test.partition(":")
    return f"`{name}` (CTest)" if kind == "ctest" else f"`{name.strip('*')}`"


def mib(value: float) -> str:
    return f"{value:.1f}"


def with_freed(warm: dict, end: dict) -> str:
    """The resident set before the sample returned what malloc keeps freed (absent in older summaries)."""
    if not warm.get("rss_with_freed_mib") or not end.get("rss_with_freed_mib"):
        return "—"
    a, b = warm["rss_with_freed_mib"], end["rss_with_freed_mib"]
    return f"{mib(a)} → {mib(b)} ({(b - a) / a:+.2%})"


def pipelines(warm: dict, end: dict) -> str:
    """The pipelines the driver had built by each sample (absent in older summaries)."""
    if "pipelines_built" not in warm:
        return "—"
    return f"{warm['pipelines_built']} → {end['pipelines_built']}"


def soak_table(summaries: list[tuple[str, dict]]) -> str:
    head = ("| run | frames | validation | tour / restarts / switches | device memory (MiB) | live allocations | "
            "pipelines built | heap in use (MiB) | heap segment (MiB) | resident (MiB) | "
            "resident with what malloc keeps freed (MiB) | validation messages |\n"
            "|:---|---:|:---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n")
    rows = []
    for name, s in summaries:
        w, e, g = s["warm"], s["end"], s["growth"]
        switches = sum(s["switches"].values())
        extra = f" / {s['window']['resizes']} resizes, {s['window']['minimises']} minimises" if "window" in s else ""
        rows.append(
            f"| {name} | {s['frames']:,} (warm-up {w['frame']:,}) | {'on' if s['validation'] else 'off'} | "
            f"{s.get('tour_configurations', 0)} / {s['restarts']} / {switches}{extra} | "
            f"{mib(w['device_used_mib'])} → {mib(e['device_used_mib'])} ({g['device_used']:+.2%}) | "
            f"{w['live_allocations']} → {e['live_allocations']} | {pipelines(w, e)} | "
            f"{mib(w['heap_mib'])} → {mib(e['heap_mib'])} ({g['heap']:+.2%}) | "
            f"{mib(w['resident_parts_mib']['heap_segment'])} → {mib(e['resident_parts_mib']['heap_segment'])} | "
            f"{mib(w['rss_mib'])} → {mib(e['rss_mib'])} ({g['rss']:+.2%}) | {with_freed(w, e)} | "
            f"{s['validation_messages']} |")
    return head + "\n".join(rows) + "\n"


def series_note(summary: dict) -> str:
    """The trend after the warm-up, from the series (sampled in whatever configuration showed)."""
    after = [p for p in summary.get("series", []) if p["frame"] >= summary["warm"]["frame"]]
    if len(after) < 4:
        return ""
    half = len(after) // 2
    mean = lambda points, key: sum(p[key] for p in points) / len(points)
    rss = mean(after[:half], "rss_mib"), mean(after[half:], "rss_mib")
    segment = (mean([p["resident_parts_mib"] for p in after[:half]], "heap_segment"),
               mean([p["resident_parts_mib"] for p in after[half:]], "heap_segment"))
    return (f"Over the {summary['frames']:,}-frame run{'' if summary['validation'] else ' without the layer'}, the "
            f"series after the warm-up (taken as it plays: nothing returned to the system first) averages "
            f"{rss[0]:.1f} MiB resident in its first half and {rss[1]:.1f} MiB in its "
            f"second ({(rss[1] - rss[0]) / rss[0]:+.2%}); the heap segment {segment[0]:.1f} and {segment[1]:.1f} MiB.\n")


def plot_series(summary: dict, path: pathlib.Path) -> bool:
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return False
    series = summary.get("series", [])
    if not series:
        return False
    frames = [p["frame"] for p in series]
    figure, axis = plt.subplots(figsize=(8, 4))
    for key, label in (("rss_mib", "resident"), ("heap_mib", "heap (malloc in use)"), ("device_used_mib", "device memory")):
        axis.plot(frames, [p[key] for p in series], label=label)
    axis.plot(frames, [p["resident_parts_mib"]["heap_segment"] for p in series], label="heap segment (resident)")
    axis.axvline(summary["warm"]["frame"], color="grey", linestyle=":", label="end of the warm-up")
    axis.set_xlabel("frame")
    axis.set_ylabel("MiB")
    axis.set_title(f"Soak, seed {summary['seed']}, {summary['frames']:,} frames, validation "
                   f"{'on' if summary['validation'] else 'off'}: memory as it plays")
    axis.legend()
    figure.tight_layout()
    figure.savefig(path, dpi=100)
    return True


def soak(script: str, args: list[str], env: dict) -> dict:
    out = tempfile.mkdtemp(prefix="sw-soak-")
    subprocess.run(["bash", str(ROOT / "tools" / "reliability" / script)] + args, check=True,
                   env={**os.environ, **env, "SW_SOAK_OUT": out})
    summaries = sorted(pathlib.Path(out).glob("*.json"))
    return json.loads(summaries[-1].read_text())


def main() -> int:
    parser = argparse.ArgumentParser()
    parser.add_argument("--build", default=str(ROOT / "build"))
    parser.add_argument("--frames", type=int, default=100000)
    parser.add_argument("--soak", action="append",
                        help="[LABEL=]SUMMARY: a summary tools/reliability/soak.sh wrote, instead of running it (the label "
                             "names its row, e.g. the build it ran)")
    parser.add_argument("--window-soak", help="a summary tools/reliability/window_soak.sh wrote, instead of running it")
    options = parser.parse_args()
    build = pathlib.Path(options.build).resolve()
    os.environ.setdefault("XDG_RUNTIME_DIR", tempfile.mkdtemp(prefix="sw-runtime-"))

    if options.soak:
        labelled = [(f.split("=", 1) if "=" in f else ("headless", f)) for f in options.soak]
        headless = [(label, json.loads(pathlib.Path(f).read_text())) for label, f in labelled]
    else:
        headless = [("headless", soak("soak.sh", [str(options.frames)], {"SW_SOAK_VALIDATION": v})) for v in ("0", "1")]
    window = (json.loads(pathlib.Path(options.window_soak).read_text()) if options.window_soak
              else soak("window_soak.sh", [], {}))

    faults = []
    for fault, happens, test, without in FAULTS:
        passed, seconds = run_test(build, test)
        faults.append(f"| {fault} | {happens} | {cite(test)}: {'passes' if passed else '**FAILS**'} ({seconds:.1f} s) | "
                      f"{without} |")
        print(f"{'ok' if passed else 'FAILED'}: {test}")

    report = pathlib.Path(tempfile.mkdtemp(prefix="sw-bad-inputs-")) / "report.json"
    subprocess.run([sys.executable, str(ROOT / "tests" / "cli" / "bad_inputs.py"), str(build / "game" / "sweetwater"),
                    str(ROOT), str(ROOT.parent / "shared"), str(build), "--report", str(report), "--run-tests"])
    rows = json.loads(report.read_text())
    inputs = []
    for r in rows:
        if r["kind"] == "run":
            outcome = f"exit {r['status']}: `{r['message'].replace('|', '/')}`"
            shown = "here" if r["ok"] else f"**NOT AS WANTED**: {r.get('why', '')}"
        else:
            outcome = r["outcome"]
            shown = f"{cite(r['test'])}: {'passes' if r['ok'] else '**FAILS**'}"
        inputs.append(f"| {r['input']} | {r['bad']} | {outcome} | {shown} |")

    # The longest run without the layer; of runs as long, the last given (the newest build).
    longest = max(reversed([s for _, s in headless]), key=lambda s: (s["frames"], not s["validation"]))
    plotted = plot_series(longest, DOC.parent / "reliability_soak.png")
    machine = f"{platform.node() or 'this machine'}, {os.cpu_count()} cores, lavapipe"
    text = DOC.read_text()
    kept = text[:text.index(MARKER)] if MARKER in text else text
    generated = f"""{MARKER}

## Measured

Written by `python3 tools/reliability/make_doc.py` on {time.strftime('%Y-%m-%d')} ({machine}).

### The soaks

Growth is from the end of the warm-up to the end, each sampled in a fresh session in the
first configuration (see "The soak"). The headless rows are `tools/reliability/soak.sh FRAMES`
(320x240, ps2.0; `SW_SOAK_VALIDATION=0` for the rows without the layer); the window row is
`tools/reliability/window_soak.sh` (the same play in a window under Xvfb, with resizes and
minimises among the inputs). The heap segment is the resident part of the main heap
(`resident_parts_mib.heap_segment`), where fragmentation shows.

{soak_table(headless + [('window (Xvfb)', window)])}
{series_note(longest)}
{'![memory against frames](reliability_soak.png)' if plotted else ''}

### Faults injected by tests

| fault | what happens | test, run now | without the handling (tried once, by reverting it) |
|---|---|---|---|
{chr(10).join(faults)}

### Every bad input

Each row was run now by `tests/cli/bad_inputs.py` (CTest's `cli.bad-inputs`): a `sweetwater` row
must exit with the status shown, never crash or hang, print one line naming the problem (shown
here as it printed it, its folder written DIR) and leave the files it was given as they were;
the others name the test that damages what a file holds.

| input | bad value | outcome | shown by |
|---|---|---|---|
{chr(10).join(inputs)}
"""
    DOC.write_text(kept.rstrip() + "\n\n" + generated)
    print(f"wrote {DOC}")
    failed = [f for f in faults if "**FAILS**" in f] + [i for i in inputs if "**" in i]
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
