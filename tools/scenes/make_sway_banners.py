#!/usr/bin/env python3
"""Writes assets/scenes/sway_banners.gltf: cloth banners hanging from a gantry bar and
tufts of grass on the floor, whose vertices swing in a wind from the renderer's time
uniform (materials with extras.sway, an amplitude in metres; shaders/include/sway.glsl).
TEXCOORD_0's v is the sway's weight: 0 stays put (a banner's top edge, a blade's root),
1 swings fully. One banner is normal-mapped and a lamp lights them, so ps1.1's highlight
and light passes sway as well.

Standard library only and deterministic, like make_courtyard.py (whose helpers it uses).
"""
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "common"))
from gltf_writer import GltfWriter  # noqa: E402
from make_courtyard import box_mesh, normal_map, panel_height, turn_minus_z_onto, untangented_mesh  # noqa: E402


def strip(b, name, x, top, width, height, z, material, rows=8):
    """A vertical strip facing +z, hanging from `top`; v = 0 at its top edge."""
    positions, normals, uvs, indices = [], [], [], []
    for j in range(rows + 1):
        t = j / rows
        for i in (0, 1):
            positions.append((x + (i - 0.5) * width, top - t * height, z))
            normals.append((0.0, 0.0, 1.0))
            uvs.append((float(i), t))
    for j in range(rows):
        a = 2 * j
        indices += [a, a + 2, a + 1, a + 1, a + 2, a + 3]
    return untangented_mesh(b, name, positions, normals, uvs, indices, material)


def tuft(b, name, material, blades=6, height=0.6):
    """Crossed blades rooted at y = 0: v = 0 at the root, 1 at the tip."""
    positions, normals, uvs, indices = [], [], [], []
    for k in range(blades):
        angle = math.pi * k / blades
        c, s = math.cos(angle), math.sin(angle)
        base = len(positions)
        for j in range(4):
            t = j / 3
            half = 0.06 * (1 - t) + 0.01
            for side in (-1, 1):
                positions.append((c * half * side, t * height, s * half * side))
                length = math.sqrt(s * s + 0.35 * 0.35 + c * c)
                normals.append((-s / length, 0.35 / length, c / length))
                uvs.append((0.5 + side * 0.5, t))
        for j in range(3):
            a = base + 2 * j
            indices += [a, a + 2, a + 1, a + 1, a + 2, a + 3]
    return untangented_mesh(b, name, positions, normals, uvs, indices, material)


def build():
    b = GltfWriter("sweetwater tools/scenes/make_sway_banners.py")
    panel_normal = b.texture("panel normal", normal_map(panel_height))
    floor = b.material("floor", (0.42, 0.44, 0.47, 1), specular_strength=0.2, shininess=16)
    wall = b.material("back wall", (0.55, 0.57, 0.6, 1), normal=panel_normal, specular_strength=0.3, shininess=24)
    bar = b.material("gantry bar", (0.3, 0.32, 0.35, 1), specular_strength=0.8, shininess=64)
    banners = []
    for name, colour, normal in (("red banner", (0.75, 0.1, 0.08, 1), None), ("ochre banner", (0.85, 0.6, 0.15, 1), None),
                                 ("steel banner", (0.6, 0.65, 0.72, 1), panel_normal), ("teal banner", (0.1, 0.5, 0.55, 1), None)):
        index = b.material(name, colour, normal=normal, specular_strength=0.3, shininess=20)
        b.gltf["materials"][index]["doubleSided"] = True
        b.gltf["materials"][index]["extras"]["sway"] = 0.25
        banners.append(index)
    grass = b.material("grass", (0.25, 0.5, 0.18, 1), specular_strength=0.1, shininess=8)
    b.gltf["materials"][grass]["doubleSided"] = True
    b.gltf["materials"][grass]["extras"]["sway"] = 0.12

    b.node({"name": "floor", "mesh": box_mesh(b, "floor", (12, 0.2, 6), floor, 0.25), "translation": [0, -0.1, 0]})
    b.node({"name": "back wall", "mesh": box_mesh(b, "back wall", (12, 5, 0.3), wall, 0.25), "translation": [0, 2.5, -2.2]})
    b.node({"name": "gantry bar", "mesh": box_mesh(b, "gantry bar", (7, 0.12, 0.12), bar), "translation": [0, 3.3, -0.4]})
    for k, material in enumerate(banners):
        x = -2.4 + 1.6 * k
        b.node({"name": f"banner {k}", "mesh": strip(b, f"banner {k}", x, 3.24, 0.8, 2.4, -0.4, material)})
    tuft_mesh = tuft(b, "grass tuft", grass)
    for k, (x, z) in enumerate(((-3.5, 0.8), (-2.2, 1.4), (-0.7, 1.0), (0.6, 1.6), (1.9, 0.9), (3.3, 1.3))):
        b.node({"name": f"grass {k}", "mesh": tuft_mesh, "translation": [x, 0.0, z]})
    b.node({"name": "sun", "rotation": list(turn_minus_z_onto((0.4, -0.75, -0.55))),
            "extensions": {"KHR_lights_punctual": {"light": 0}}})
    b.node({"name": "lamp", "translation": [1.2, 2.2, 1.0], "extensions": {"KHR_lights_punctual": {"light": 1}}})
    b.node({"name": "camera", "camera": 0, "translation": [0, 2.0, 7.0],
            "rotation": [math.sin(-0.05), 0, 0, math.cos(-0.05)]})
    b.gltf["cameras"] = [{"type": "perspective", "perspective": {"yfov": 0.75, "znear": 0.1, "zfar": 40}}]
    b.gltf["extensionsUsed"] = ["KHR_lights_punctual"]
    b.gltf["extensions"] = {"KHR_lights_punctual": {"lights": [
        {"name": "sun", "type": "directional", "color": [1.0, 0.97, 0.92], "intensity": 1.3},
        {"name": "lamp", "type": "point", "color": [1.0, 0.7, 0.4], "intensity": 25.0, "range": 7.0}]}}
    return b.finish()


if __name__ == "__main__":
    out = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parents[2] / "assets/scenes/sway_banners.gltf"
    out.write_text(build())
    print(f"wrote {out}")
