#!/usr/bin/env python3
"""Writes assets/scenes/blood_crate.gltf: a crate with a sloping lid on a floor, its lid and
its front blood receivers, for `sweetwater view --blood` and the blood atlas's seams.

Unlike the blood wall's, this atlas cannot continue one chart into the next: the lid's
chart is turned by 90 degrees (its u runs down the slope, its v along the crate, right
to left) and placed apart from the front's (u along the crate, left to right; v down). Where the lid's lower edge is
the front's top edge in the world, the atlas finds a seam (renderer/render/blood_seams.hpp)
and links the two charts' edge texels, so blood that runs down the lid runs on down the
front. A node with extras.blood_source aims the spray at the lid.

Standard library only and deterministic, like make_courtyard.py (whose helpers it uses).
"""
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "common"))
from make_blood_wall import flat_mesh, grid, sun_and_camera  # noqa: E402
from gltf_writer import GltfWriter, cross, dot, png  # noqa: E402
from make_courtyard import box_mesh, normal_map, panel_height, solid_grey, turn_minus_z_onto  # noqa: E402

WIDTH, DEPTH = 1.2, 1.0            # the crate's footprint (x, z), its front at z = FRONT_Z
FRONT_HEIGHT, BACK_HEIGHT = 0.6, 1.4
FRONT_Z = 0.5


def polygon(b, name, points, normal, material):
    """A flat convex polygon (a fan), no blood atlas: the crate's sides and back."""
    tangent = tuple(points[1][k] - points[0][k] for k in range(3))
    length = math.sqrt(sum(c * c for c in tangent))
    tangent = tuple(c / length for c in tangent)
    bitangent = cross(normal, tangent)
    uv0 = [(dot(p, tangent), dot(p, bitangent)) for p in points]
    indices = []
    for i in range(1, len(points) - 1):
        indices += [0, i, i + 1]
    return flat_mesh(b, name, points, [normal] * len(points), [tangent + (1.0,)] * len(points), uv0, indices, material)


def build():
    b = GltfWriter("sweetwater tools/scenes/make_blood_crate.py")
    panel_normal = b.texture("panel normal", normal_map(panel_height))
    wood = b.texture("crate grey", png(32, 32, solid_grey(150)))
    # A plain lid: the panel map's grooves would pool the blood before it reaches the edge.
    lid = b.material("crate lid", (0.62, 0.58, 0.52, 1), diffuse=wood, specular_strength=0.4, shininess=32)
    front = b.material("crate front", (0.62, 0.58, 0.52, 1), normal=panel_normal, diffuse=wood, specular_strength=0.4,
                       shininess=32)
    for receiver in (lid, front):
        b.gltf["materials"][receiver]["extras"]["blood"] = True
    side = b.material("crate side", (0.55, 0.52, 0.47, 1), specular_strength=0.3, shininess=24)
    ground = b.material("ground", (0.30, 0.31, 0.33, 1), specular_strength=0.1, shininess=8)

    half = WIDTH / 2
    back_z = FRONT_Z - DEPTH
    slope = (0.0, FRONT_HEIGHT - BACK_HEIGHT, DEPTH)  # down the lid, from its back edge to its front edge
    slope_length = math.sqrt(sum(c * c for c in slope))
    lid_normal = (0.0, DEPTH / slope_length, (BACK_HEIGHT - FRONT_HEIGHT) / slope_length)
    # The lid: u down the slope, v along -x (so that it faces up); its chart at the atlas's
    # top right, turned and mirrored against the front's along the edge they share.
    lid_mesh = grid(b, "lid", (half, BACK_HEIGHT, back_z), slope, (-WIDTH, 0, 0), lid_normal,
                    tuple(c / slope_length for c in slope), 1.0, (0.55, 0.05), (4, 4), lid)
    # The front: u along +x, v down; its chart at the atlas's left, apart from the lid's.
    front_mesh = grid(b, "front", (-half, FRONT_HEIGHT, FRONT_Z), (WIDTH, 0, 0), (0, -FRONT_HEIGHT, 0), (0.0, 0.0, 1.0),
                      (1.0, 0.0, 0.0), 1.0, (0.05, 0.05), (4, 3), front)
    left = polygon(b, "left side", [(-half, 0, back_z), (-half, 0, FRONT_Z), (-half, FRONT_HEIGHT, FRONT_Z),
                                    (-half, BACK_HEIGHT, back_z)], (-1.0, 0.0, 0.0), side)
    right = polygon(b, "right side", [(half, 0, FRONT_Z), (half, 0, back_z), (half, BACK_HEIGHT, back_z),
                                      (half, FRONT_HEIGHT, FRONT_Z)], (1.0, 0.0, 0.0), side)
    back = polygon(b, "back", [(half, 0, back_z), (-half, 0, back_z), (-half, BACK_HEIGHT, back_z), (half, BACK_HEIGHT, back_z)],
                   (0.0, 0.0, -1.0), side)
    ground_mesh = box_mesh(b, "ground", (6, 0.2, 5), ground, 0.25)
    for name, mesh in (("lid", lid_mesh), ("front", front_mesh), ("left side", left), ("right side", right), ("back", back)):
        b.node({"name": name, "mesh": mesh})
    b.node({"name": "ground", "mesh": ground_mesh, "translation": [0, -0.1, 0.5]})
    b.node({"name": "blood source", "translation": [0.2, 2.2, 1.4],
            "rotation": list(turn_minus_z_onto((-0.2, -1.2, -1.4))), "extras": {"blood_source": True}})
    # Pitched down from the eye at (0, 2.0, 2.6) towards the crate's middle.
    sun_and_camera(b, [0, 2.0, 2.6], math.atan2(1.3, 2.4))
    return b.finish()


if __name__ == "__main__":
    out = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parents[2] / "assets/scenes/blood_crate.gltf"
    out.write_text(build())
    print(f"wrote {out}")
