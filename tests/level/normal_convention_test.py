#!/usr/bin/env python3
"""The generators' normal maps follow glTF's convention (tools/common/gltf_writer.py's
height_to_normal): +X right, +Y up in the image (towards row 0), +Z out of the surface.
The renderer reads them so (renderer/scene/vertex_generation.cpp: the bitangent is
-dP/dv). A map with green flipped (DirectX's convention) lights every bump from below.

    python3 tests/level/normal_convention_test.py [SOURCE_ROOT]
"""
import pathlib
import struct
import sys
import zlib

root = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(root / "tools" / "common"))
from gltf_writer import height_to_normal, png  # noqa: E402

PERIOD = 16
failures = []


def check(what, condition, detail):
    print(("ok   " if condition else "FAIL ") + what + f": {detail}")
    if not condition:
        failures.append(what)


def decode_png(data):
    """(width, height, rows of RGBA tuples) of a PNG as png() writes it (RGBA8, filter 0)."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, idat = 8, b""
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height = struct.unpack(">II", body[:8])
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw, stride = zlib.decompress(idat), width * 4 + 1
    rows = []
    for y in range(height):
        line = raw[y * stride:(y + 1) * stride]
        assert line[0] == 0, "png() writes filter type 0"
        rows.append([tuple(line[1 + 4 * x:5 + 4 * x]) for x in range(width)])
    return width, height, rows


# Away from the edges, where the ramps below wrap around the period.
INSIDE = [(x, y) for y in range(2, PERIOD - 2) for x in range(2, PERIOD - 2)]

flat = height_to_normal(lambda x, y: 0.5, PERIOD)
check("a flat field points straight out", all(flat(x, y) == (128, 128, 255, 255) for x, y in INSIDE), flat(8, 8))

# Higher at row 0: the surface rises towards +Y, so its normal leans to -Y (down the image).
rising_up = height_to_normal(lambda x, y: -y / PERIOD, PERIOD)
pixels = [rising_up(x, y) for x, y in INSIDE]
check("a field rising towards row 0 (+Y) leans its normal to -Y", all(p[1] < 128 for p in pixels), f"green {pixels[0][1]}")
check("... and not sideways", all(p[0] == 128 for p in pixels), f"red {pixels[0][0]}")

# Higher to the right: the surface rises towards +X, so its normal leans to -X.
rising_right = height_to_normal(lambda x, y: x / PERIOD, PERIOD)
pixels = [rising_right(x, y) for x, y in INSIDE]
check("a field rising to the right (+X) leans its normal to -X", all(p[0] < 128 for p in pixels), f"red {pixels[0][0]}")
check("... and not up or down", all(p[1] == 128 for p in pixels), f"green {pixels[0][1]}")

# A bump in the middle: its upper side (towards row 0) faces +Y, its right side +X. This
# is what a viewer sees: lit from above, a glTF map's bumps look raised.
CENTRE = PERIOD // 2
bump = height_to_normal(lambda x, y: max(0.0, 4.0 - abs(x - CENTRE) - abs(y - CENTRE)) / 4.0, PERIOD)
upper, lower = bump(CENTRE, CENTRE - 2), bump(CENTRE, CENTRE + 2)
left, right = bump(CENTRE - 2, CENTRE), bump(CENTRE + 2, CENTRE)
check("a bump's upper side faces up (+Y)", upper[1] > 128 > lower[1], f"green above {upper[1]}, below {lower[1]}")
check("a bump's right side faces right (+X)", right[0] > 128 > left[0], f"red right {right[0]}, left {left[0]}")

# The PNG keeps row 0 at the top (the first scanline), where +Y points.
width, height, rows = decode_png(png(PERIOD, PERIOD, bump))
check("png() stores the map row by row from the top",
      (width, height) == (PERIOD, PERIOD) and rows[CENTRE - 2][CENTRE] == upper and rows[CENTRE + 2][CENTRE] == lower,
      f"row {CENTRE - 2}: {rows[CENTRE - 2][CENTRE]}, row {CENTRE + 2}: {rows[CENTRE + 2][CENTRE]}")

if failures:
    print(f"{len(failures)} check(s) failed: the normal maps do not follow glTF's convention (+Y up in the image)")
    sys.exit(1)
print("normal maps follow glTF's convention: +X right, +Y up in the image, +Z out")
