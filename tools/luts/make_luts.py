#!/usr/bin/env python3
"""Writes the .cube tables the tier matrix and the tests look through (assets/luts):
warm_contrast.cube, a 17^3 table as a colourist would hand over: more contrast (an S-curve
on the encoded values), a warmer balance, and a little more saturation (it mixes
channels, which ps1.1's per-channel curves cannot follow); identity.cube, which changes
nothing, at 2^3.

Standard library only, and deterministic: the same bytes every run (tests/level checks it).
Usage: make_luts.py [OUT] writes both into assets/luts, or the one OUT names (its file
name is the table's: warm_contrast.cube or identity.cube) where OUT says.
"""
import sys
from pathlib import Path


def smoothstep(x):
    x = min(max(x, 0.0), 1.0)
    return x * x * (3.0 - 2.0 * x)


def warm_contrast(r, g, b):
    luma = 0.2126 * r + 0.7152 * g + 0.0722 * b
    r, g, b = (luma + (c - luma) * 1.15 for c in (r, g, b))      # saturation
    r, g, b = (c + 0.35 * (smoothstep(c) - c) for c in (r, g, b))  # contrast
    return r * 1.06, g * 1.0, b * 0.90                              # warmth


def identity(r, g, b):
    return r, g, b


def table(title, size, colour):
    lines = [f'TITLE "{title}"', "# Sweet Water tools/luts/make_luts.py", f"LUT_3D_SIZE {size}",
             "DOMAIN_MIN 0.0 0.0 0.0", "DOMAIN_MAX 1.0 1.0 1.0"]
    step = 1.0 / (size - 1)
    for b in range(size):  # red varies fastest
        for g in range(size):
            for r in range(size):
                out = colour(r * step, g * step, b * step)
                lines.append(" ".join(f"{min(max(c, 0.0), 1.0):.6f}" for c in out))
    return "\n".join(lines) + "\n"


TABLES = {"warm_contrast.cube": ("warm contrast", 17, warm_contrast), "identity.cube": ("identity", 2, identity)}


def main():
    if len(sys.argv) > 1:
        out = Path(sys.argv[1])
        named = next((name for name in TABLES if out.name.endswith(name)), None)
        if named is None:
            sys.exit(f"make_luts.py: {out}: the file name must end in one of {', '.join(TABLES)}")
        targets = {named: out}
    else:
        folder = Path(__file__).resolve().parents[2] / "assets" / "luts"
        targets = {name: folder / name for name in TABLES}
    for name, path in targets.items():
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(table(*TABLES[name]))
        print(f"wrote {path}")


if __name__ == "__main__":
    main()
