"""The one glTF 2.0 writer of Sweet Water's generators (tools/level, tools/characters,
tools/scenes), standard library only: one embedded buffer, embedded PNG images, and the
PNG and normal-map helpers the generators' textures are made with.

    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "common"))
    from gltf_writer import GltfWriter

    writer = GltfWriter("sweetwater tools/...")
    texture = writer.texture("panel normal", png(64, 64, height_to_normal(panel_height, 64)))
    material = writer.material("wall", (1, 1, 1, 1), normal=texture)
    mesh = writer.mesh("wall", [writer.primitive(material, indices, POSITION=..., NORMAL=...)])
    writer.node({"name": "wall", "mesh": mesh})
    text = writer.finish()

Deterministic: the same bytes on every run and machine. JSON keys are sorted, floats are
rounded to 6 decimals when the document is written (the binary buffer holds the float32
values as given), accessors' min/max are those of the stored float32 values, and there
are no timestamps.
"""
import base64
import json
import math
import struct
import zlib

ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER = 34962, 34963
UNSIGNED_BYTE, UNSIGNED_SHORT, UNSIGNED_INT, FLOAT = 5121, 5123, 5125, 5126
LINEAR, LINEAR_MIPMAP_LINEAR, REPEAT = 9729, 9987, 10497

_FORMAT = {UNSIGNED_BYTE: "B", UNSIGNED_SHORT: "H", UNSIGNED_INT: "I", FLOAT: "f"}
_WIDTH = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}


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
# A face's four corners as (du, dv): du along its tangent, dv along its bitangent.
# Triangles (0, 1, 2) and (0, 2, 3) of them are counter-clockwise seen from outside.
QUAD_CORNERS = ((-1, -1), (1, -1), (1, 1), (-1, 1))


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def box_quads(lo, hi):
    """The box from corner lo to corner hi as six quads, in BOX_FACES's order: yields
    (normal, tangent, bitangent, corners), corners = [(position, du, dv)] in QUAD_CORNERS's
    order."""
    centre = [(a + b) / 2 for a, b in zip(lo, hi)]
    half = [(b - a) / 2 for a, b in zip(lo, hi)]
    for n, t in BOX_FACES:
        b = cross(n, t)
        corners = [(tuple(centre[i] + (n[i] + t[i] * du + b[i] * dv) * half[i] for i in range(3)), du, dv)
                   for du, dv in QUAD_CORNERS]
        yield n, t, b, corners


# ---------------------------------------------------------------------------------------
# Textures.

def png(width, height, pixel):
    """RGBA8 PNG bytes; pixel(x, y) -> (r, g, b, a) with 0..255 integers."""
    raw = bytearray()
    for y in range(height):
        raw.append(0)  # filter type "none" per scanline: simple and deterministic
        for x in range(width):
            raw.extend(pixel(x, y))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    header = struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(bytes(raw), 9)) + chunk(b"IEND", b"")


def clamp_byte(value):
    return max(0, min(255, int(round(value))))


def height_to_normal(height, period, strength=2.0):
    """A tangent-space normal map's pixel(x, y) (for png()) from a height field height(x, y)
    that tiles every `period` texels (neighbours wrap around at the edges).

    OpenGL / glTF convention, as the renderer reads it: +X to the right in the image
    (increasing u), +Y up in the image (towards row 0, decreasing v), +Z out of the surface.
    So a surface that rises towards row 0 leans its normal down the image (green < 128), one
    that rises to the right leans it left (red < 128), and a flat one is (128, 128, 255).
    (DirectX's convention flips green: a map made for it shows bumps lit from below.)

    strength scales the slopes (central differences over two texels) before normalizing."""
    def pixel(x, y):
        dx = height((x + 1) % period, y) - height((x - 1) % period, y)
        dy = height(x, (y - 1) % period) - height(x, (y + 1) % period)  # uphill towards +Y, row 0
        n = (-dx * strength, -dy * strength, 1.0)
        length = math.sqrt(sum(c * c for c in n))
        return tuple(clamp_byte((c / length * 0.5 + 0.5) * 255) for c in n) + (255,)
    return pixel


# ---------------------------------------------------------------------------------------
# Geometry.

class MeshData:
    """One primitive's vertex lists, filled in world space (the node stays at the origin);
    attributes() gives them to GltfWriter.primitive()."""

    def __init__(self):
        self.positions, self.normals, self.tangents, self.uvs, self.indices = [], [], [], [], []
        self.atlas_uvs = []  # TEXCOORD_1, for blood receivers: all of a primitive's vertices or none

    def attributes(self):
        """POSITION, NORMAL, TANGENT, TEXCOORD_0 and (where given) TEXCOORD_1, in that order."""
        attributes = {"POSITION": self.positions, "NORMAL": self.normals, "TANGENT": self.tangents,
                      "TEXCOORD_0": self.uvs}
        if self.atlas_uvs:
            assert len(self.atlas_uvs) == len(self.positions), "TEXCOORD_1 for some vertices only"
            attributes["TEXCOORD_1"] = self.atlas_uvs
        return attributes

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


# ---------------------------------------------------------------------------------------
# The document.

class GltfWriter:
    """A glTF document with one embedded buffer. Each accessor gets a bufferView of its own,
    except animation data (accessor(..., animation=True)): that shares one bufferView,
    appended last by finish(), and identical animation accessors (a clip's key times, a
    constant channel) are stored once. Nodes, cameras, skins, animations and extensions
    the caller adds to .gltf directly where there is no method for them."""

    def __init__(self, generator, scene_name=None):
        self.binary = bytearray()
        self.gltf = {"asset": {"version": "2.0", "generator": generator},
                     "buffers": [], "bufferViews": [], "accessors": [], "meshes": [], "nodes": [],
                     "materials": [], "textures": [], "images": [], "samplers": [],
                     "scenes": [{"nodes": []}], "scene": 0}
        if scene_name is not None:
            self.gltf["scenes"][0]["name"] = scene_name
        self.animation_data = bytearray()
        self.animation_accessors = []  # indices of the accessors that live in animation_data
        self.shared = {}  # (type, component type, min/max, bytes) -> animation accessor index

    @staticmethod
    def _pad(blob):
        while len(blob) % 4:
            blob.append(0)

    def view(self, data, target=None):
        """A bufferView of data (4-byte aligned in the buffer); returns its index."""
        self._pad(self.binary)
        view = {"buffer": 0, "byteOffset": len(self.binary), "byteLength": len(data)}
        if target is not None:
            view["target"] = target
        self.binary.extend(data)
        self.gltf["bufferViews"].append(view)
        return len(self.gltf["bufferViews"]) - 1

    def accessor(self, values, kind, component_type=FLOAT, target=None, minmax=False, animation=False):
        """An accessor of `kind` ("SCALAR", "VEC3", "MAT4", ...) over values: a list of
        tuples (one per element) or of numbers (the components one after another).
        minmax: min/max of the stored values (float32 rounded: the validator compares
        against those). Returns its index."""
        width = _WIDTH[kind]
        flat = [c for v in values for c in (v if isinstance(v, (tuple, list)) else (v,))]
        assert len(flat) % width == 0, f"{len(flat)} components do not make {kind}s"
        fmt = "<%d%s" % (len(flat), _FORMAT[component_type])
        data = struct.pack(fmt, *flat)
        key = (kind, component_type, minmax, data)
        if animation and key in self.shared:
            return self.shared[key]
        accessor = {"componentType": component_type, "count": len(flat) // width, "type": kind}
        if animation:
            self._pad(self.animation_data)
            accessor["byteOffset"] = len(self.animation_data)  # in the animation view, made by finish()
            self.animation_data.extend(data)
            self.animation_accessors.append(len(self.gltf["accessors"]))
            self.shared[key] = len(self.gltf["accessors"])
        else:
            accessor["bufferView"] = self.view(data, target)
        if minmax:
            stored = struct.unpack(fmt, data)
            accessor["min"] = [min(stored[i::width]) for i in range(width)]
            accessor["max"] = [max(stored[i::width]) for i in range(width)]
        self.gltf["accessors"].append(accessor)
        return len(self.gltf["accessors"]) - 1

    def texture(self, name, png_bytes):
        """An embedded PNG image and a texture of it (repeating, trilinear); returns the
        texture's index, for material()."""
        if not self.gltf["samplers"]:
            self.gltf["samplers"].append({"magFilter": LINEAR, "minFilter": LINEAR_MIPMAP_LINEAR,
                                          "wrapS": REPEAT, "wrapT": REPEAT})
        self.gltf["images"].append({"name": name, "mimeType": "image/png",
                                    "uri": "data:image/png;base64," + base64.b64encode(png_bytes).decode()})
        self.gltf["textures"].append({"name": name, "sampler": 0, "source": len(self.gltf["images"]) - 1})
        return len(self.gltf["textures"]) - 1

    def material(self, name, colour, diffuse=None, normal=None, specular=None, emissive=None,
                 emissive_factor=None, specular_strength=0.5, shininess=32.0, roughness=0.6):
        """A material with the renderer's Blinn-Phong extras (extras.specularStrength and
        .shininess); diffuse, normal, specular and emissive are texture indices. The specular
        map is carried by KHR_materials_specular (strength in the alpha channel), the
        standard home for it. Returns its index; add more extras to .gltf["materials"][i]."""
        pbr = {"baseColorFactor": list(colour), "metallicFactor": 0.0, "roughnessFactor": roughness}
        m = {"name": name, "pbrMetallicRoughness": pbr,
             "extras": {"specularStrength": specular_strength, "shininess": shininess}}
        if diffuse is not None:
            pbr["baseColorTexture"] = {"index": diffuse}
        if normal is not None:
            m["normalTexture"] = {"index": normal}
        if specular is not None:
            m["extensions"] = {"KHR_materials_specular": {"specularTexture": {"index": specular}}}
        if emissive is not None:
            m["emissiveTexture"] = {"index": emissive}
        if emissive_factor is not None:
            m["emissiveFactor"] = list(emissive_factor)
        self.gltf["materials"].append(m)
        return len(self.gltf["materials"]) - 1

    def primitive(self, material, indices, index_type=UNSIGNED_INT, **attributes):
        """A triangle-list primitive for mesh(): attributes as NAME=rows (POSITION=[(x, y, z)],
        ...), written in the order given and then the indices. JOINTS_n are unsigned bytes,
        the others float; POSITION gets min/max."""
        accessors = {}
        for name, rows in attributes.items():
            component_type = UNSIGNED_BYTE if name.startswith("JOINTS_") else FLOAT
            accessors[name] = self.accessor(rows, "VEC%d" % len(rows[0]), component_type, ARRAY_BUFFER,
                                            minmax=name == "POSITION")
        return {"attributes": accessors, "indices": self.accessor(indices, "SCALAR", index_type, ELEMENT_ARRAY_BUFFER),
                "material": material}

    def mesh(self, name, primitives):
        """A mesh of primitives (from primitive()); returns its index."""
        self.gltf["meshes"].append({"name": name, "primitives": primitives})
        return len(self.gltf["meshes"]) - 1

    def node(self, node, parent=None):
        """Adds a node (a dict in glTF form) under parent (a node index) or as a scene root;
        returns its index."""
        self.gltf["nodes"].append(node)
        index = len(self.gltf["nodes"]) - 1
        if parent is None:
            self.gltf["scenes"][0]["nodes"].append(index)
        else:
            self.gltf["nodes"][parent].setdefault("children", []).append(index)
        return index

    def finish(self):
        """The document as JSON text (the buffer as a data URI), ending in a newline. Empty
        top-level arrays are left out (glTF forbids them: the validator's EMPTY_ENTITY)."""
        if self.animation_data:
            self._pad(self.binary)
            self.gltf["bufferViews"].append({"buffer": 0, "byteOffset": len(self.binary),
                                             "byteLength": len(self.animation_data)})
            self.binary.extend(self.animation_data)
            for index in self.animation_accessors:
                self.gltf["accessors"][index]["bufferView"] = len(self.gltf["bufferViews"]) - 1
            self.animation_data = bytearray()
        self.gltf["buffers"] = [{"byteLength": len(self.binary),
                                 "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(self.binary)).decode()}]
        document = {key: value for key, value in self.gltf.items() if not (isinstance(value, list) and not value)}
        return json.dumps(rounded(document), indent=1, sort_keys=True) + "\n"
