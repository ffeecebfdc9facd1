#!/usr/bin/env python3
"""Writes assets/demos/prison_ship.replay: the bundled demo that plays
assets/levels/prison_ship.gltf from the spawn to the exit (format: docs/game-core.md).

    python3 tools/level/make_demo.py [OUT.replay]

The demo is written as readable moves ("walk left 40 steps", "tap fire 6 times"),
tuned by playing it with build-*/tests/level/sw_level_replay_trace, which prints where
the player is at each step. The test level.LevelDemo.* checks it still completes.
"""
import sys
from pathlib import Path

SEED = 19700101  # any value; fixed so the demo's state hash is stable
LEFT, RIGHT, AHEAD = (-1.0, 0.0), (1.0, 0.0), (0.0, 0.0)


class Script:
    def __init__(self):
        self.lines = []

    def hold(self, steps, buttons="none", aim=AHEAD, note=None):
        if note:
            self.lines.append("# " + note)
        self.lines.append(f"{steps} {buttons} {aim[0]:g} {aim[1]:g}")
        return self

    def tap_fire(self, shots, steps_per_shot, also="", aim=RIGHT, note=None):
        """Semi-automatic weapons fire once per press: press one step, release the rest."""
        if note:
            self.lines.append("# " + note)
        held = also + "+fire" if also else "fire"
        for _ in range(shots):
            self.hold(1, held, aim)
            self.hold(steps_per_shot - 1, also or "none", aim)
        return self

    def text(self):
        return "\n".join(["sweetwater-replay 1", f"seed {SEED}", "level prison_ship"] + self.lines) + "\n"


def demo():
    s = Script()
    s.hold(30, "left", note="cell block: walk left over the pistol ammo, towards the crates")
    s.hold(10)
    s.tap_fire(7, 20, aim=LEFT, note="the pistol guard, over the crates")
    s.hold(12, "left")
    s.hold(20, "left+jump", note="over the crates")
    s.hold(112, "left", note="his dropped ammo, on to the balconies")
    s.hold(24, "left+jump", note="onto the low red balcony")
    s.hold(4)
    s.hold(12, "left")
    s.hold(26, "left+jump", note="onto the high one")
    s.hold(8)
    s.hold(40, "right+jump", note="up onto the gantry")
    s.hold(10, "right")
    s.hold(1, "reload").hold(80)
    s.tap_fire(6, 20, aim=RIGHT, note="the SMG guard on the gantry, from behind the pipes")
    s.hold(30, "right")
    s.hold(20, "right+jump", note="over the pipes, then his SMG and the SMG ammo by the door")
    s.hold(245, "right", note="through the door and down the shaft, onto the ledge with the shotgun")
    s.hold(20, "left", note="off the ledge, down to the lower hold")
    s.hold(50)
    s.hold(1, "next", note="shotgun -> SMG")
    s.hold(40, "right", note="the checkpoint")
    s.hold(35, "fire", aim=RIGHT, note="the shotgun guard, before he closes in")
    s.hold(1, "reload").hold(100, note="reload")
    s.hold(84, "right", note="over his shotgun shells")
    s.hold(25, "right+jump", note="over the crate")
    s.hold(137, "right", note="his shotgun shells, then off the edge into the engine room")
    s.hold(30, "right+jump", note="up the red balconies: the low one ...")
    s.hold(4, "right")
    s.hold(30, "right+jump", note="... the high one")
    s.hold(20, "right")
    s.hold(30, "right+jump", note="the exit ledge, against the rifle guard's cover")
    s.hold(20, "right")
    s.hold(30, "right+jump", note="over the cover, into the exit")
    s.hold(120, "right")
    return s.text()


if __name__ == "__main__":
    default = Path(__file__).resolve().parents[2] / "assets/demos/prison_ship.replay"
    out = Path(sys.argv[1]) if len(sys.argv) > 1 else default
    out.write_bytes(demo().encode("ascii"))
    print(f"wrote {out}")
