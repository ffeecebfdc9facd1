#!/usr/bin/env python3
"""Writes assets/scenes/courtyard.gltf: a small normal-mapped, shadowed test scene
(ground grating, crates, a pillar, a sun and a point light, a camera).

Standard library only, and deterministic: the same bytes every run, so the committed
file can be checked against a fresh build of it (tests/scenes).
"""
import base64
import json
import math
import struct
import sys
import zlib
from pathlib import Path


def png(width, height, pixel):
    """RGBA8 PNG bytes; pixel(x, y) -> (r, g, b, a)."""
    raw = bytearray()
    for y in range(height):
        raw.append(0)
        for x in range(width):
            raw.extend(pixel(x, y))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    header = struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(bytes(raw), 9)) + chunk(b"IEND", b"")


def height_to_normal(size, height):
    def pixel(x, y):
        dx = height((x + 1) % size, y) - height((x - 1) % size, y)
        dy = height(x, (y + 1) % size) - height(x, (y - 1) % size)
        n = (-dx * 2.0, -dy * 2.0, 1.0)
        length = math.sqrt(sum(c * c for c in n))
        return tuple(int(round((c / length * 0.5 + 0.5) * 255)) for c in n) + (255,)
    return pixel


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


def solid_grey(level):
    return lambda x, y: (level + (x * 7 + y * 13) % 9, level + (x * 5 + y * 3) % 7, level + 6, 255)


class Builder:
    def __init__(self):
        self.binary = bytearray()
        self.gltf = {"asset": {"version": "2.0", "generator": "sweetwater tools/scenes/make_courtyard.py"},
                     "buffers": [], "bufferViews": [], "accessors": [], "meshes": [], "nodes": [],
                     "materials": [], "textures": [], "images": [], "samplers": [
                         {"magFilter": 9729, "minFilter": 9987, "wrapS": 10497, "wrapT": 10497}],
                     "scenes": [{"nodes": []}], "scene": 0}

    def view(self, data, target):
        while len(self.binary) % 4:
            self.binary.append(0)
        offset = len(self.binary)
        self.binary.extend(data)
        self.gltf["bufferViews"].append({"buffer": 0, "byteOffset": offset, "byteLength": len(data), "target": target})
        return len(self.gltf["bufferViews"]) - 1

    def accessor(self, values, kind, components, target, minmax=False):
        flat = [c for v in values for c in (v if isinstance(v, tuple) else (v,))]
        fmt = "<%d%s" % (len(flat), "I" if kind == "SCALAR" else "f")
        accessor = {"bufferView": self.view(struct.pack(fmt, *flat), target),
                    "componentType": 5125 if kind == "SCALAR" else 5126, "count": len(values), "type": kind}
        if minmax:
            accessor["min"] = [min(v[i] for v in values) for i in range(components)]
            accessor["max"] = [max(v[i] for v in values) for i in range(components)]
        self.gltf["accessors"].append(accessor)
        return len(self.gltf["accessors"]) - 1

    def image(self, name, data):
        uri = "data:image/png;base64," + base64.b64encode(data).decode()
        self.gltf["images"].append({"name": name, "uri": uri})
        self.gltf["textures"].append({"sampler": 0, "source": len(self.gltf["images"]) - 1})
        return len(self.gltf["textures"]) - 1

    def material(self, name, color, normal=None, base=None, specular=0.4, shininess=32.0, emissive=None):
        m = {"name": name, "pbrMetallicRoughness": {"baseColorFactor": list(color), "metallicFactor": 0.0,
                                                    "roughnessFactor": 0.6},
             "extras": {"specularStrength": specular, "shininess": shininess}}
        if normal is not None:
            m["normalTexture"] = {"index": normal}
        if base is not None:
            m["pbrMetallicRoughness"]["baseColorTexture"] = {"index": base}
        if emissive is not None:
            m["emissiveFactor"] = list(emissive)
        self.gltf["materials"].append(m)
        return len(self.gltf["materials"]) - 1

    def box_mesh(self, name, size, material, uv_scale=1.0):
        sx, sy, sz = (s / 2 for s in size)
        faces = [((1, 0, 0), (0, 0, -1)), ((-1, 0, 0), (0, 0, 1)), ((0, 1, 0), (1, 0, 0)),
                 ((0, -1, 0), (1, 0, 0)), ((0, 0, 1), (1, 0, 0)), ((0, 0, -1), (-1, 0, 0))]
        positions, normals, uvs, indices = [], [], [], []
        for n, t in faces:
            b = (n[1] * t[2] - n[2] * t[1], n[2] * t[0] - n[0] * t[2], n[0] * t[1] - n[1] * t[0])
            base = len(positions)
            for du, dv in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                p = tuple((n[i] + t[i] * du + b[i] * dv) * (sx, sy, sz)[i] for i in range(3))
                extent_u = sum(abs(t[i]) * size[i] for i in range(3))
                extent_v = sum(abs(b[i]) * size[i] for i in range(3))
                positions.append(p)
                normals.append(tuple(float(c) for c in n))
                uvs.append(((du * 0.5 + 0.5) * extent_u * uv_scale, (0.5 - dv * 0.5) * extent_v * uv_scale))
            indices += [base, base + 1, base + 2, base, base + 2, base + 3]
        return self.mesh(name, positions, normals, uvs, indices, material)

    def mesh(self, name, positions, normals, uvs, indices, material):
        """One mesh of one primitive; returns its index."""
        primitive = {"attributes": {"POSITION": self.accessor(positions, "VEC3", 3, 34962, True),
                                    "NORMAL": self.accessor(normals, "VEC3", 3, 34962),
                                    "TEXCOORD_0": self.accessor(uvs, "VEC2", 2, 34962)},
                     "indices": self.accessor(indices, "SCALAR", 1, 34963), "material": material}
        self.gltf["meshes"].append({"name": name, "primitives": [primitive]})
        return len(self.gltf["meshes"]) - 1

    def node(self, node):
        self.gltf["nodes"].append(node)
        self.gltf["scenes"][0]["nodes"].append(len(self.gltf["nodes"]) - 1)

    def finish(self):
        # glTF forbids empty top-level arrays (the validator's EMPTY_ENTITY), and a sampler
        # no texture uses is noise.
        if not self.gltf["textures"]:
            del self.gltf["samplers"]
        for key in [key for key, value in self.gltf.items() if isinstance(value, list) and not value]:
            del self.gltf[key]
        self.gltf["buffers"] = self.gltf.get("buffers", [])
        self.gltf["buffers"].append({"byteLength": len(self.binary),
                                     "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(self.binary)).decode()})
        return json.dumps(self.gltf, indent=1, sort_keys=True) + "\n"


def build():
    b = Builder()
    grating_normal = b.image("grating normal", png(64, 64, height_to_normal(64, grating_height)))
    panel_normal = b.image("panel normal", png(64, 64, height_to_normal(64, panel_height)))
    concrete = b.image("steel grey", png(32, 32, solid_grey(150)))
    floor = b.material("floor grating", (0.55, 0.57, 0.60, 1), normal=grating_normal, base=concrete, specular=0.6,
                       shininess=48)
    wall = b.material("wall panel", (0.62, 0.64, 0.68, 1), normal=panel_normal, specular=0.5, shininess=40)
    red = b.material("red balcony", (0.85, 0.12, 0.10, 1), normal=panel_normal, specular=0.7, shininess=64)
    lamp = b.material("lamp", (1.0, 0.8, 0.4, 1), specular=0.0, emissive=(1.0, 0.7, 0.3))

    ground = b.box_mesh("ground", (16, 0.2, 10), floor, 0.25)
    crate = b.box_mesh("crate", (1.5, 1.5, 1.5), wall, 0.5)
    balcony = b.box_mesh("balcony", (4, 0.4, 1.5), red, 0.5)
    pillar = b.box_mesh("pillar", (0.8, 4, 0.8), wall, 0.5)
    bulb = b.box_mesh("lamp", (0.3, 0.3, 0.3), lamp)
    back = b.box_mesh("back wall", (16, 6, 0.4), wall, 0.25)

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
