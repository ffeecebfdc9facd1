#!/usr/bin/env python3
"""Writes assets/scenes/courtyard.gltf: a small normal-mapped, shadowed test scene
(ground grating, crates, a pillar, a sun and a point light, a camera).

Standard library only, and deterministic: the same bytes every run, so the committed
file can be checked against a fresh build of it (tests/scenes). The writer is
tools/common/gltf_writer.py; the helpers here (box_mesh, normal_map, panel_height, ...)
serve the other scene generators too.
"""
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "common"))
from gltf_writer import GltfWriter, box_quads, height_to_normal, png  # noqa: E402

TEXTURE_SIZE = 64  # the normal maps' size, and the period their height fields tile with


def grating_height(x, y):
    """Floor grating: raised bars every 16 texels, with bevelled edges."""
    u, v = x % 16, y % 16
    bar = min(u, 15 - u, v, 15 - v)
    return min(bar, 3) / 3.0


def panel_height(x, y):
    """Wall panel: a recessed seam around a square plate, and rivets."""
    u, v = x % 32, y % 32
    edge = min(u, 31 - u, v, 31 - v)
    rivet = 1.0 if (u - 5) ** 2 + (v - 5) ** 2 < 5 else 0.0
    return min(edge, 2) / 2.0 + rivet * 0.6


def turn_minus_z_onto(shine):
    """The quaternion (x, y, z, w) that turns a node's -Z onto `shine` (glTF lights shine
    along their node's -Z), about an axis in the xy plane."""
    length = math.sqrt(sum(c * c for c in shine))
    shine = tuple(c / length for c in shine)
    axis = (shine[1], -shine[0], 0.0)  # (0, 0, -1) x shine
    axis_length = math.sqrt(sum(c * c for c in axis))
    angle = math.acos(-shine[2])
    return tuple(c / axis_length * math.sin(angle / 2) for c in axis) + (math.cos(angle / 2),)


def normal_map(height):
    """PNG bytes of the normal map of a height field that tiles every TEXTURE_SIZE texels."""
    return png(TEXTURE_SIZE, TEXTURE_SIZE, height_to_normal(height, TEXTURE_SIZE))


def solid_grey(level):
    return lambda x, y: (level + (x * 7 + y * 13) % 9, level + (x * 5 + y * 3) % 7, level + 6, 255)


def box_mesh(b, name, size, material, uv_scale=1.0):
    """A box of `size` centred on its node, without tangents; each face's UVs run from 0
    to its size in metres times uv_scale. Returns the mesh's index."""
    positions, normals, uvs, indices = [], [], [], []
    for n, t, bitangent, corners in box_quads([-s / 2 for s in size], [s / 2 for s in size]):
        extent_u = sum(abs(t[i]) * size[i] for i in range(3))
        extent_v = sum(abs(bitangent[i]) * size[i] for i in range(3))
        base = len(positions)
        for p, du, dv in corners:
            positions.append(p)
            normals.append(tuple(float(c) for c in n))
            uvs.append(((du * 0.5 + 0.5) * extent_u * uv_scale, (0.5 - dv * 0.5) * extent_v * uv_scale))
        indices += [base, base + 1, base + 2, base, base + 2, base + 3]
    return untangented_mesh(b, name, positions, normals, uvs, indices, material)


def untangented_mesh(b, name, positions, normals, uvs, indices, material):
    """One mesh of one primitive (POSITION, NORMAL, TEXCOORD_0); returns its index. The
    renderer makes the tangents (renderer/scene/vertex_generation.cpp)."""
    return b.mesh(name, [b.primitive(material, indices, POSITION=positions, NORMAL=normals, TEXCOORD_0=uvs)])


def build():
    b = GltfWriter("sweetwater tools/scenes/make_courtyard.py")
    grating_normal = b.texture("grating normal", normal_map(grating_height))
    panel_normal = b.texture("panel normal", normal_map(panel_height))
    concrete = b.texture("steel grey", png(32, 32, solid_grey(150)))
    floor = b.material("floor grating", (0.55, 0.57, 0.60, 1), normal=grating_normal, diffuse=concrete,
                       specular_strength=0.6, shininess=48)
    wall = b.material("wall panel", (0.62, 0.64, 0.68, 1), normal=panel_normal, specular_strength=0.5, shininess=40)
    red = b.material("red balcony", (0.85, 0.12, 0.10, 1), normal=panel_normal, specular_strength=0.7, shininess=64)
    lamp = b.material("lamp", (1.0, 0.8, 0.4, 1), specular_strength=0.0, emissive_factor=(1.0, 0.7, 0.3))

    ground = box_mesh(b, "ground", (16, 0.2, 10), floor, 0.25)
    crate = box_mesh(b, "crate", (1.5, 1.5, 1.5), wall, 0.5)
    balcony = box_mesh(b, "balcony", (4, 0.4, 1.5), red, 0.5)
    pillar = box_mesh(b, "pillar", (0.8, 4, 0.8), wall, 0.5)
    bulb = box_mesh(b, "lamp", (0.3, 0.3, 0.3), lamp)
    back = box_mesh(b, "back wall", (16, 6, 0.4), wall, 0.25)

    b.node({"name": "ground", "mesh": ground, "translation": [0, -0.1, 0]})
    b.node({"name": "back wall", "mesh": back, "translation": [0, 3, -4.2]})
    b.node({"name": "crate A", "mesh": crate, "translation": [-2.5, 0.75, 0.5]})
    b.node({"name": "crate B", "mesh": crate, "translation": [-1.0, 0.75, -0.5],
            "rotation": [0, math.sin(0.3), 0, math.cos(0.3)]})
    b.node({"name": "crate C", "mesh": crate, "translation": [-1.8, 2.25, 0.0],
            "rotation": [0, math.sin(-0.2), 0, math.cos(-0.2)]})
    b.node({"name": "pillar", "mesh": pillar, "translation": [2.5, 2.0, -1.0]})
    b.node({"name": "balcony", "mesh": balcony, "translation": [4.5, 2.6, -3.2]})
    b.node({"name": "lamp", "mesh": bulb, "translation": [0.8, 2.2, 1.2],
            "extensions": {"KHR_lights_punctual": {"light": 1}}})
    # The sun: glTF lights shine along their node's -Z; this one points down and back.
    pitch, yaw = -0.95, 0.55
    qx = (math.sin(pitch / 2) * math.cos(yaw / 2), math.sin(yaw / 2) * math.cos(pitch / 2),
          -math.sin(pitch / 2) * math.sin(yaw / 2), math.cos(pitch / 2) * math.cos(yaw / 2))
    b.node({"name": "sun", "rotation": list(qx), "extensions": {"KHR_lights_punctual": {"light": 0}}})
    # Side camera of a 2.5D game, slightly above and looking down.
    b.node({"name": "camera", "camera": 0, "translation": [0, 3.2, 9.5],
            "rotation": [math.sin(-0.14), 0, 0, math.cos(-0.14)]})
    b.gltf["cameras"] = [{"type": "perspective", "perspective": {"yfov": 0.75, "znear": 0.1, "zfar": 60}}]
    b.gltf["extensionsUsed"] = ["KHR_lights_punctual"]
    b.gltf["extensions"] = {"KHR_lights_punctual": {"lights": [
        {"name": "sun", "type": "directional", "color": [1.0, 0.97, 0.92], "intensity": 1.3},
        {"name": "lamp", "type": "point", "color": [1.0, 0.65, 0.3], "intensity": 60.0, "range": 8.0}]}}
    return b.finish()


if __name__ == "__main__":
    out = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parents[2] / "assets/scenes/courtyard.gltf"
    out.write_text(build())
    print(f"wrote {out}")
