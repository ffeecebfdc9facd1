#!/usr/bin/env python3
"""The level generator refuses blood charts that touch: blood would cross between rooms."""
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(sys.argv[1]) / "tools" / "level"))
import make_level  # noqa: E402
import prison_ship_layout as layout  # noqa: E402

make_level.check_blood_atlas()  # the shipped layout passes
first, second = layout.ROOMS[0][0], layout.ROOMS[1][0]
u0, v0 = layout.BLOOD_ATLAS_CHARTS[first]
rows = make_level.covered_texels(layout.ROOMS[0][4] - layout.ROOMS[0][2])
layout.BLOOD_ATLAS_CHARTS[second] = (u0, v0 + rows)  # right under the first chart's last row
try:
    make_level.check_blood_atlas()
except AssertionError as error:
    assert second in str(error) and first in str(error), error
    print(f"refused: {error}")
    sys.exit(0)
print(f"{second}'s chart touching {first}'s was not refused")
sys.exit(1)
