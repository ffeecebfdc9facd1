#!/usr/bin/env python3
"""Writes assets/scenes/ramp_figures.gltf: the course article's falloff + specular shader
on smooth shapes (a sphere, a capsule, a torus) over a plain floor, in the side view of
the game. The shapes' materials ask for it with extras.shading = "ramp"
(docs/tiers.md, "Ramp shading"); the floor is lit as usual.

Standard library only and deterministic, like make_courtyard.py (whose helpers it uses).
"""
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "common"))
from gltf_writer import GltfWriter  # noqa: E402
from make_courtyard import box_mesh, turn_minus_z_onto, untangented_mesh  # noqa: E402


def lathe(builder, name, profile, material, segments=48):
    """A surface of revolution around y: profile is [(radius, y, normal_r, normal_y)]."""
    positions, normals, uvs, indices = [], [], [], []
    for i in range(segments + 1):
        angle = 2 * math.pi * i / segments
        c, s = math.cos(angle), math.sin(angle)
        for j, (r, y, nr, ny) in enumerate(profile):
            positions.append((r * c, y, r * s))
            length = math.hypot(nr, ny) or 1.0
            normals.append((nr * c / length, ny / length, nr * s / length))
            uvs.append((i / segments, j / (len(profile) - 1)))
    rows = len(profile)
    for i in range(segments):
        for j in range(rows - 1):
            a, b = i * rows + j, (i + 1) * rows + j
            indices += [a, b + 1, a + 1, a, b, b + 1]  # counter-clockwise seen from outside
    return untangented_mesh(builder, name, positions, normals, uvs, indices, material)


def sphere_profile(radius, rings=24):
    out = []
    for j in range(rings + 1):
        phi = math.pi * j / rings  # from the top down, so the winding faces outwards
        out.append((radius * math.sin(phi), radius * math.cos(phi), math.sin(phi), math.cos(phi)))
    return out


def capsule_profile(radius, half_length, rings=12):
    top = [(radius * math.sin(p), half_length + radius * math.cos(p), math.sin(p), math.cos(p))
           for p in (math.pi / 2 * j / rings for j in range(rings + 1))]
    bottom = [(radius * math.sin(p), -half_length + radius * math.cos(p), math.sin(p), math.cos(p))
              for p in (math.pi / 2 + math.pi / 2 * j / rings for j in range(rings + 1))]
    return top + bottom


def torus_profile(major, minor, rings=24):
    out = []
    for j in range(rings + 1):
        theta = math.pi / 2 - 2 * math.pi * j / rings  # the tube's cross-section, outer side first
        out.append((major + minor * math.cos(theta), minor * math.sin(theta), math.cos(theta), math.sin(theta)))
    return out


def build():
    b = GltfWriter("sweetwater tools/scenes/make_ramp_figures.py")
    floor = b.material("floor", (0.45, 0.47, 0.50, 1), specular_strength=0.2, shininess=16)
    figures = []
    for name, colour, shininess in (("orange ramp", (0.95, 0.45, 0.12, 1), 40.0),
                                    ("teal ramp", (0.15, 0.62, 0.66, 1), 24.0),
                                    ("ivory ramp", (0.92, 0.88, 0.78, 1), 64.0)):
        index = b.material(name, colour, specular_strength=0.6, shininess=shininess)
        b.gltf["materials"][index]["extras"]["shading"] = "ramp"
        figures.append(index)
    ground = box_mesh(b, "floor", (14, 0.2, 8), floor, 0.25)
    sphere = lathe(b, "sphere", sphere_profile(1.1), figures[0])
    capsule = lathe(b, "capsule", capsule_profile(0.6, 0.7), figures[1])
    torus = lathe(b, "torus", torus_profile(0.9, 0.35), figures[2])
    b.node({"name": "floor", "mesh": ground, "translation": [0, -0.1, 0]})
    b.node({"name": "sphere", "mesh": sphere, "translation": [-3.0, 1.1, 0.0]})
    b.node({"name": "capsule", "mesh": capsule, "translation": [0.0, 1.3, -0.5]})
    # Stood up, facing the camera, so its hole shows the outline on both rims.
    b.node({"name": "torus", "mesh": torus, "translation": [3.0, 1.3, 0.3],
            "rotation": [math.sin(math.pi / 4), 0, 0, math.cos(math.pi / 4)]})
    # The sun shines from above the camera's left shoulder: its node's -Z turned onto `shine`.
    sun = turn_minus_z_onto((0.45, -0.75, -0.5))
    b.node({"name": "sun", "rotation": list(sun), "extensions": {"KHR_lights_punctual": {"light": 0}}})
    b.node({"name": "camera", "camera": 0, "translation": [0, 2.4, 8.5],
            "rotation": [math.sin(-0.09), 0, 0, math.cos(-0.09)]})
    b.gltf["cameras"] = [{"type": "perspective", "perspective": {"yfov": 0.75, "znear": 0.1, "zfar": 60}}]
    b.gltf["extensionsUsed"] = ["KHR_lights_punctual"]
    b.gltf["extensions"] = {"KHR_lights_punctual": {"lights": [
        {"name": "sun", "type": "directional", "color": [1.0, 0.97, 0.92], "intensity": 1.4}]}}
    return b.finish()


if __name__ == "__main__":
    out = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parents[2] / "assets/scenes/ramp_figures.gltf"
    out.write_text(build())
    print(f"wrote {out}")
