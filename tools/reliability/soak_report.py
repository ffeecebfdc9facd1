#!/usr/bin/env python3
"""Prints a soak summary's figures and fails on what a soak must not show.

    soak_report.py SUMMARY [--window]

Exits 1 on a validation message, or growth above 1% of device memory or (headless) of
the resident set between the end of the warm-up and the end; with --window, also when no
resize or no minimise was played (a window's few thousand frames are judged on device
memory and validation; the resident set's bound is the long headless soak's).
"""
import json
import sys

LIMIT = 0.01


def main() -> int:
    summary = json.load(open(sys.argv[1]))
    window = "--window" in sys.argv[2:]
    g, warm, end = summary["growth"], summary["warm"], summary["end"]
    print(f"  restarts {summary['restarts']} (deaths {summary['deaths']}, exits {summary['completions']}), "
          f"pauses {summary['pauses']}, switches {summary['switches']}, tour {summary['tour_configurations']} configurations")
    if "window" in summary:
        w = summary["window"]
        print(f"  window: {w['resizes']} resizes, {w['minimises']} minimises ({w['frames_not_drawn']} frames not drawn), "
              f"{w['swapchain_recreations']} swapchains re-created")
    before = (f"{warm['rss_with_freed_mib']:.1f} -> {end['rss_with_freed_mib']:.1f} MiB"
              if warm.get("rss_with_freed_mib") and end.get("rss_with_freed_mib") else "—")
    print(f"  resident     {warm['rss_mib']:.1f} -> {end['rss_mib']:.1f} MiB ({g['rss']:+.2%}) once freed memory is returned;"
          f" {before} before")
    print(f"  heap         {warm['heap_mib']:.1f} -> {end['heap_mib']:.1f} MiB in use ({g['heap']:+.2%}), "
          f"{warm['heap_free_mib']:.1f} -> {end['heap_free_mib']:.1f} MiB free in it")
    print(f"  device used  {warm['device_used_mib']:.1f} -> {end['device_used_mib']:.1f} MiB ({g['device_used']:+.2%}), "
          f"reserved {warm['device_reserved_mib']:.1f} -> {end['device_reserved_mib']:.1f} MiB")
    print(f"  live allocations {warm['live_allocations']} -> {end['live_allocations']}; particles in use at most "
          f"{summary['pools']['particles_in_use_high_water']} of {summary['pools']['particle_capacity']}")
    if "pipelines_built" in warm:
        print(f"  pipelines built by the driver {warm['pipelines_built']} -> {end['pipelines_built']}, "
              f"held {end['pipelines_held']}; shader variants {warm['shader_variants']} -> {end['shader_variants']}")
    print(f"  validation {'on' if summary['validation'] else 'off'}, messages {summary['validation_messages']}")
    bad = []
    if summary["validation_messages"]:
        bad.append(f"{summary['validation_messages']} validation messages")
    if g["device_used"] > LIMIT:
        bad.append(f"device memory grew {g['device_used']:+.2%}")
    if not window and g["rss"] > LIMIT:
        bad.append(f"the resident set grew {g['rss']:+.2%}")
    if window and not (summary["window"]["resizes"] and summary["window"]["minimises"]):
        bad.append("no resize or no minimise was played")
    if bad:
        print(f"soak: FAILED ({'; '.join(bad)})")
        return 1
    print("soak: passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
