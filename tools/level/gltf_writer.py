"""A small deterministic glTF 2.0 writer: one embedded buffer, embedded PNG images,
box geometry with normals, tangents and world-space UVs, nodes with extras.

Deterministic: no dict ordering surprises (json.dumps sort_keys), floats rounded to
6 decimals before they are written, no timestamps.
"""
import base64
import json
import math
import struct

ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER = 34962, 34963
FLOAT, UNSIGNED_INT = 5126, 5125
LINEAR, LINEAR_MIPMAP_LINEAR, REPEAT = 9729, 9987, 10497


def rounded(value):
    """Round floats (recursively) so the JSON never shows 0.30000000000000004."""
    if isinstance(value, float):
        r = round(value, 6)
        return 0.0 if r == 0 else r  # no "-0.0"
    if isinstance(value, (list, tuple)):
        return [rounded(v) for v in value]
    if isinstance(value, dict):
        return {k: rounded(v) for k, v in value.items()}
    return value


# The six faces of an axis-aligned box: (normal, tangent); bitangent = normal x tangent.
BOX_FACES = [((1, 0, 0), (0, 0, -1)), ((-1, 0, 0), (0, 0, 1)), ((0, 1, 0), (1, 0, 0)),
             ((0, -1, 0), (1, 0, 0)), ((0, 0, 1), (1, 0, 0)), ((0, 0, -1), (-1, 0, 0))]


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


class MeshData:
    """Triangles of one material: boxes appended in world space (the node stays at the origin)."""

    def __init__(self):
        self.positions, self.normals, self.tangents, self.uvs, self.indices = [], [], [], [], []
        self.atlas_uvs = []  # TEXCOORD_1, for blood receivers: all of a primitive's vertices or none

    def add_box(self, lo, hi, texels_per_metre=0.5, skip_back=True, cell=3.0, only_front=False, skip_front=False,
                atlas=None):
        """A box from corner lo to corner hi. UVs come from world position so neighbouring
        boxes tile seamlessly. The back face (-z) is never seen by the side camera and is
        left out to save triangles. Each face is a grid of quads at most `cell` metres on
        a side: the tiers that light per vertex (ps1.1, ps2.0's extra lights) need vertices
        where the light changes, as levels built for vertex lighting had.

        only_front / skip_front keep or drop the +z face (a blood receiver is its own
        primitive). atlas = (u0, v0, texels per metre, atlas size): the +z face's
        TEXCOORD_1, from its top-left corner at texel (u0, v0), v growing downwards as
        TEXCOORD_0's does."""
        centre = tuple((a + b) / 2 for a, b in zip(lo, hi))
        half = tuple((b - a) / 2 for a, b in zip(lo, hi))
        for n, t in BOX_FACES:
            if skip_back and n == (0, 0, -1):
                continue
            if (only_front and n != (0, 0, 1)) or (skip_front and n == (0, 0, 1)):
                continue
            b = cross(n, t)
            extent_t = 2 * sum(abs(t[i]) * half[i] for i in range(3))
            extent_b = 2 * sum(abs(b[i]) * half[i] for i in range(3))
            steps_t = max(1, math.ceil(extent_t / cell - 1e-9))
            steps_b = max(1, math.ceil(extent_b / cell - 1e-9))
            base = len(self.positions)
            for j in range(steps_b + 1):
                dv = -1 + 2 * j / steps_b
                for i in range(steps_t + 1):
                    du = -1 + 2 * i / steps_t
                    p = tuple(centre[k] + (n[k] + t[k] * du + b[k] * dv) * half[k] for k in range(3))
                    self.positions.append(p)
                    self.normals.append(tuple(float(c) for c in n))
                    self.tangents.append(tuple(float(c) for c in t) + (1.0,))
                    self.uvs.append((dot(p, t) * texels_per_metre, -dot(p, b) * texels_per_metre))
                    if atlas is not None:
                        u0, v0, density, size = atlas
                        self.atlas_uvs.append(((u0 + (p[0] - lo[0]) * density) / size, (v0 + (hi[1] - p[1]) * density) / size))
            row = steps_t + 1
            for j in range(steps_b):
                for i in range(steps_t):
                    a = base + j * row + i
                    self.indices += [a, a + 1, a + row + 1, a, a + row + 1, a + row]


class GltfWriter:
    def __init__(self, generator):
        self.binary = bytearray()
        self.gltf = {"asset": {"version": "2.0", "generator": generator},
                     "buffers": [], "bufferViews": [], "accessors": [], "meshes": [], "nodes": [],
                     "materials": [], "textures": [], "images": [],
                     "samplers": [{"magFilter": LINEAR, "minFilter": LINEAR_MIPMAP_LINEAR, "wrapS": REPEAT, "wrapT": REPEAT}],
                     "scenes": [{"name": "prison ship", "nodes": []}], "scene": 0}
        self.texture_by_name = {}

    def _view(self, data, target):
        while len(self.binary) % 4:
            self.binary.append(0)
        offset = len(self.binary)
        self.binary.extend(data)
        self.gltf["bufferViews"].append({"buffer": 0, "byteOffset": offset, "byteLength": len(data), "target": target})
        return len(self.gltf["bufferViews"]) - 1

    def _accessor(self, values, kind, components, target, minmax=False):
        flat = [c for v in values for c in (v if isinstance(v, tuple) else (v,))]
        scalar = kind == "SCALAR"
        data = struct.pack("<%d%s" % (len(flat), "I" if scalar else "f"), *flat)
        accessor = {"bufferView": self._view(data, target), "componentType": UNSIGNED_INT if scalar else FLOAT,
                    "count": len(values), "type": kind}
        if minmax:
            # The validator checks min/max against the stored float32 values, so round-trip them.
            as_f32 = [struct.unpack("<f", struct.pack("<f", c))[0] for c in flat]
            accessor["min"] = [min(as_f32[i::components]) for i in range(components)]
            accessor["max"] = [max(as_f32[i::components]) for i in range(components)]
        self.gltf["accessors"].append(accessor)
        return len(self.gltf["accessors"]) - 1

    def texture(self, name, png_bytes):
        self.gltf["images"].append({"name": name, "mimeType": "image/png",
                                    "uri": "data:image/png;base64," + base64.b64encode(png_bytes).decode()})
        self.gltf["textures"].append({"name": name, "sampler": 0, "source": len(self.gltf["images"]) - 1})
        self.texture_by_name[name] = len(self.gltf["textures"]) - 1

    def material(self, name, colour, diffuse=None, normal=None, specular=None, emissive=None,
                 emissive_factor=None, specular_strength=0.5, shininess=32.0):
        """A material with the renderer's Blinn-Phong extras. The specular map is carried by
        KHR_materials_specular (strength in the alpha channel), the standard home for it."""
        pbr = {"baseColorFactor": list(colour), "metallicFactor": 0.0, "roughnessFactor": 0.6}
        m = {"name": name, "pbrMetallicRoughness": pbr,
             "extras": {"specularStrength": specular_strength, "shininess": shininess}}
        if diffuse:
            pbr["baseColorTexture"] = {"index": self.texture_by_name[diffuse]}
        if normal:
            m["normalTexture"] = {"index": self.texture_by_name[normal]}
        if specular:
            m["extensions"] = {"KHR_materials_specular": {"specularTexture": {"index": self.texture_by_name[specular]}}}
        if emissive:
            m["emissiveTexture"] = {"index": self.texture_by_name[emissive]}
        if emissive_factor:
            m["emissiveFactor"] = list(emissive_factor)
        self.gltf["materials"].append(m)
        return len(self.gltf["materials"]) - 1

    def mesh(self, name, parts):
        """parts: [(material index, MeshData)], one primitive each; empty parts are dropped."""
        primitives = []
        for material, data in parts:
            if not data.indices:
                continue
            attributes = {
                "POSITION": self._accessor(data.positions, "VEC3", 3, ARRAY_BUFFER, minmax=True),
                "NORMAL": self._accessor(data.normals, "VEC3", 3, ARRAY_BUFFER),
                "TANGENT": self._accessor(data.tangents, "VEC4", 4, ARRAY_BUFFER),
                "TEXCOORD_0": self._accessor(data.uvs, "VEC2", 2, ARRAY_BUFFER)}
            if data.atlas_uvs:
                assert len(data.atlas_uvs) == len(data.positions), "TEXCOORD_1 for some vertices only"
                attributes["TEXCOORD_1"] = self._accessor(data.atlas_uvs, "VEC2", 2, ARRAY_BUFFER)
            primitives.append({"attributes": attributes,
                               "indices": self._accessor(data.indices, "SCALAR", 1, ELEMENT_ARRAY_BUFFER),
                               "material": material})
        self.gltf["meshes"].append({"name": name, "primitives": primitives})
        return len(self.gltf["meshes"]) - 1

    def node(self, node, parent=None):
        """Adds a node (a dict in glTF form) under parent (a node index) or as a scene root."""
        self.gltf["nodes"].append(node)
        index = len(self.gltf["nodes"]) - 1
        if parent is None:
            self.gltf["scenes"][0]["nodes"].append(index)
        else:
            self.gltf["nodes"][parent].setdefault("children", []).append(index)
        return index

    def finish(self):
        self.gltf["buffers"].append({"byteLength": len(self.binary),
                                     "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(self.binary)).decode()})
        return json.dumps(rounded(self.gltf), indent=1, sort_keys=True) + "\n"
