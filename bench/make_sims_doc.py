#!/usr/bin/env python3
"""Regenerates the measured part of docs/sims.md from full `swbench blood|particles|sort --json` runs.

    python3 bench/make_sims_doc.py build/bench/swbench

Everything above the marker line in docs/sims.md is kept; the tables below it are
rewritten. With matplotlib installed it also writes docs/sims_blood.png (time per
step against the error from the reference).
"""
import json
import pathlib
import platform
import subprocess
import sys

MARKER = "<!-- swbench tables: everything below is written by bench/make_sims_doc.py -->"
DOC = pathlib.Path(__file__).resolve().parent.parent / "docs" / "sims.md"


def run_swbench(swbench: str, sim: str) -> list[dict]:
    run = subprocess.run([swbench, sim, "--json"], capture_output=True, text=True, check=True)
    return [json.loads(line) for line in run.stdout.splitlines() if line.strip()]


def fmt(value, spec: str) -> str:
    return "n/a" if value is None else format(value, spec)


def table(rows: list[dict]) -> str:
    head = ("| grid | precision | rounding | steps | wet | threshold | ms/step | mass drift (rel) | min value | "
            "L1 vs reference | largest texel error | = CPU mirror |\n"
            "|---:|:---|:---|---:|---:|---:|---:|---:|---:|---:|---:|:---|\n")
    mirror = {True: "yes", False: "**NO**", None: "—"}
    body = "".join(
        f"| {r['grid']}² | {r['precision']} | {r['rounding'] or '—'} | {r['steps']} | {r['wet_fraction']:.0%} | "
        f"{r['threshold']:g} | {fmt(r['ms_per_step'], '.3f')} | {fmt(r['mass_drift_rel'], '.2e')} | "
        f"{fmt(r['min_value'], '.2e')} | {fmt(r['l1_vs_reference'], '.2e')} | {fmt(r['max_abs_error'], '.2e')} | "
        f"{mirror[r['equals_cpu_model']]} |\n" for r in rows)
    return head + body


def label(row: dict) -> str:
    return f"{row['precision']} {row['rounding']}" if row["rounding"] else row["precision"]


def tile_ratios(rows: list[dict]) -> str:
    lines = []
    for precision in ("fixed32", "fp32", "fp16"):
        for grid in sorted({r["grid"] for r in rows if r["steps"] <= 20}):
            by_wet = {r["wet_fraction"]: r["ms_per_step"] for r in rows
                      if r["grid"] == grid and r["precision"] == precision and r["threshold"] == 0 and r["steps"] <= 20}
            if 0.01 in by_wet and 1.0 in by_wet and by_wet[1.0]:
                lines.append(f"| {grid}² | {precision} | {by_wet[0.01] / by_wet[1.0]:.1%} |")
    return "| grid | precision | 1% wet step / 100% wet step |\n|---:|:---|---:|\n" + "\n".join(lines) + "\n"


def particle_table(rows: list[dict]) -> str:
    head = ("| alive | emitters | ms/step | analytic error (mm) after 1.5 s | drag spread 30/60/144 Hz | "
            "bandwidth fraction | copy GB/s |\n|---:|---:|---:|---:|---:|---:|---:|\n")
    body = "".join(
        f"| {r['count']:,} | {r['emitters']} | {fmt(r['ms_per_step'], '.3f')} | {fmt(r['analytic_error_mm'], '.3f')} | "
        f"{fmt(r['drag_rel_spread'], '.1e')} | {fmt(r['bandwidth_fraction'], '.3f')} | {fmt(r['copy_gb_per_s'], '.2f')} |\n"
        for r in rows)
    return head + body


def sort_table(rows: list[dict]) -> str:
    head = ("| pool | alive | dispatches run / recorded | ms per sort | ordered |\n"
            "|---:|---:|---:|---:|:---|\n")
    body = "".join(
        f"| {r['capacity']:,} | {r['alive']:,} | {r['dispatches_run']} / {r['dispatches']} | "
        f"{fmt(r['ms_per_sort'], '.3f')} | {'yes' if r['ordered'] else 'NO'} |\n" for r in rows)
    return head + body


def pyplot():
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        return plt
    except ImportError:
        return None


NO_PLOT = "(matplotlib is not installed here: no plot; the tables hold the same figures.)\n"


def plot(rows: list[dict]) -> str:
    plt = pyplot()
    if plt is None:
        return NO_PLOT
    figure, axes = plt.subplots(figsize=(6, 4))
    for precision, marker in (("fixed32", "o"), ("fp32", "s"), ("fp16", "^")):
        points = [(r["ms_per_step"], r["l1_vs_reference"]) for r in rows
                  if r["precision"] == precision and r["l1_vs_reference"]]
        if points:
            axes.scatter(*zip(*points), marker=marker, label=precision)
    axes.set_xscale("log")
    axes.set_yscale("log")
    axes.set_xlabel("ms per step")
    axes.set_ylabel("relative L1 vs double reference")
    axes.legend()
    figure.tight_layout()
    figure.savefig(DOC.parent / "sims_blood.png", dpi=100)
    return "![time per step against error](sims_blood.png)\n"


def plot_against_steps(rows: list[dict]) -> str:
    """The error of each storage and rounding against the run's length, threshold off."""
    plt = pyplot()
    if plt is None:
        return NO_PLOT
    figure, axes = plt.subplots(figsize=(6, 4))
    runs: dict[str, list[tuple[int, float]]] = {}
    for r in rows:
        if r["threshold"] == 0 and r["l1_vs_reference"]:
            runs.setdefault(label(r), []).append((r["steps"], r["l1_vs_reference"]))
    for name, points in runs.items():
        if len(points) > 1:
            axes.plot(*zip(*sorted(points)), marker="o", label=name)
    axes.axhline(1e-4, color="grey", linestyle=":", label="100k-step goal (fixed32)")
    axes.set_xscale("log")
    axes.set_yscale("log")
    axes.set_xlabel("steps")
    axes.set_ylabel("relative L1 vs double reference")
    axes.legend(fontsize="small")
    figure.tight_layout()
    figure.savefig(DOC.parent / "sims_blood_steps.png", dpi=100)
    return "![error against steps](sims_blood_steps.png)\n"


def main() -> int:
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    rows = run_swbench(sys.argv[1], "blood")
    particles = run_swbench(sys.argv[1], "particles")
    sorts = run_swbench(sys.argv[1], "sort")
    accuracy = [r for r in rows if r["grid"] == 128]
    timing = [r for r in rows if r["grid"] != 128]
    text = DOC.read_text() if DOC.exists() else ""
    kept = text.split(MARKER)[0].rstrip() + "\n\n" if MARKER in text else text
    generated = (f"{MARKER}\n\n"
                 f"Produced by `python3 bench/make_sims_doc.py build/bench/swbench` "
                 f"(`swbench blood|particles|sort --json`) on {platform.machine()}, {platform.system()}; the device is the "
                 f"first Vulkan device (llvmpipe when run in CI). Times are device timestamps per step.\n\n"
                 f"### Accuracy (128² field, 25% wet)\n\n"
                 f"Each run with the threshold off prints a row at 1k, 3k, 10k, 30k and 100k steps (fp16 to 10k); "
                 f"`= CPU mirror` says whether the GPU's fixed-point field equals `advanceFixed`'s bit for bit at "
                 f"that step.\n\n{table(accuracy)}\n"
                 f"### Error against steps\n\n{plot_against_steps(accuracy)}\n"
                 f"### Cost against grid size and wet area\n\n{table(timing)}\n"
                 f"### Active tiles: a 1% wet step against a fully wet step\n\n{tile_ratios(timing)}\n"
                 f"### Time against error\n\n{plot(rows)}\n"
                 f"### Particles (`swbench particles --json`)\n\n"
                 f"One burst alive through the timed steps, or 150 emitters live at once (the last row); the "
                 f"error is against the analytic path, the spread between 30, 60 and 144 Hz runs under drag, and "
                 f"the bandwidth fraction the bytes moved per second over the `vkCmdCopyBuffer` rate the same run "
                 f"measured.\n\n{particle_table(particles)}\n"
                 f"### The ps3.0 particle sort (`swbench sort --json`)\n\n"
                 f"The median of 9 sorts; `ordered` checks the result read back.\n\n{sort_table(sorts)}")
    DOC.write_text(kept + generated)
    print(f"wrote {DOC} ({len(rows)} blood, {len(particles)} particle and {len(sorts)} sort settings)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
