#!/usr/bin/env python3
"""Writes assets/scenes/blood_wall.gltf: a riveted steel wall standing on a strip of floor,
both blood receivers (materials with extras.blood = true), for `sweetwater view --blood`
and the blood film's goldens.

The two receivers share one blood atlas (TEXCOORD_1) laid out so that the wall's bottom
edge and the floor's back edge are neighbouring texel rows: blood that runs down the
wall crosses onto the floor and pools there, with no seam to handle. Texel density is the
same on both (64 texels per metre in a 256-texel atlas). The atlas's axes follow
TEXCOORD_0's, as blood_gloss.frag assumes. A node with extras.blood_source is where the
spray comes from (its -Z axis aims at the wall).

Standard library only and deterministic, like make_courtyard.py (whose helpers it uses).
"""
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "common"))
from gltf_writer import GltfWriter, png  # noqa: E402
from make_courtyard import box_mesh, normal_map, panel_height, solid_grey, turn_minus_z_onto  # noqa: E402

WALL_WIDTH, WALL_HEIGHT, FLOOR_DEPTH = 4.0, 3.0, 1.0
ATLAS_METRES = 4.0  # the atlas spans 4 m on each side: the wall's 3 m, then the floor's 1 m


def flat_mesh(b, name, positions, normals, tangents, uv0, indices, material, uv1=None):
    """A one-primitive mesh from its vertex lists (TEXCOORD_1 when given); returns its index."""
    attributes = {"POSITION": positions, "NORMAL": normals, "TANGENT": tangents, "TEXCOORD_0": uv0}
    if uv1 is not None:
        attributes["TEXCOORD_1"] = uv1
    return b.mesh(name, [b.primitive(material, indices, **attributes)])


def sun_and_camera(b, camera_translation, camera_pitch):
    """What both blood scenes end with: the sun from above the camera's left shoulder (its
    node's -Z turned onto the light's direction) and a perspective camera pitched down."""
    sun = turn_minus_z_onto((0.35, -0.7, -0.62))
    b.node({"name": "sun", "rotation": list(sun), "extensions": {"KHR_lights_punctual": {"light": 0}}})
    b.node({"name": "camera", "camera": 0, "translation": camera_translation,
            "rotation": [math.sin(-camera_pitch / 2), 0, 0, math.cos(-camera_pitch / 2)]})
    b.gltf["cameras"] = [{"type": "perspective", "perspective": {"yfov": 0.7, "znear": 0.1, "zfar": 40}}]
    b.gltf["extensionsUsed"] = ["KHR_lights_punctual"]
    b.gltf["extensions"] = {"KHR_lights_punctual": {"lights": [
        {"name": "sun", "type": "directional", "color": [1.0, 0.97, 0.92], "intensity": 1.5}]}}


def grid(b, name, corner, along_u, along_v, normal, tangent, uv0_scale, atlas_origin, cells, material):
    """A flat grid: corner + s * along_u + t * along_v for s, t in [0, 1]; TEXCOORD_1 is the
    atlas position, metres / ATLAS_METRES from atlas_origin along the same axes."""
    nu, nv = cells
    positions, normals, tangents, uv0, uv1, indices = [], [], [], [], [], []
    len_u = math.sqrt(sum(c * c for c in along_u))
    len_v = math.sqrt(sum(c * c for c in along_v))
    for j in range(nv + 1):
        for i in range(nu + 1):
            s, t = i / nu, j / nv
            positions.append(tuple(corner[k] + s * along_u[k] + t * along_v[k] for k in range(3)))
            normals.append(normal)
            tangents.append(tangent + (1.0,))
            uv0.append((s * len_u * uv0_scale, t * len_v * uv0_scale))
            uv1.append((atlas_origin[0] + s * len_u / ATLAS_METRES, atlas_origin[1] + t * len_v / ATLAS_METRES))
    for j in range(nv):
        for i in range(nu):
            a = j * (nu + 1) + i
            indices += [a, a + nu + 1, a + 1, a + 1, a + nu + 1, a + nu + 2]
    return flat_mesh(b, name, positions, normals, tangents, uv0, indices, material, uv1)


def build():
    b = GltfWriter("sweetwater tools/scenes/make_blood_wall.py")
    panel_normal = b.texture("panel normal", normal_map(panel_height))
    steel = b.texture("steel grey", png(32, 32, solid_grey(160)))
    wall = b.material("wall panel", (0.66, 0.68, 0.72, 1), normal=panel_normal, diffuse=steel, specular_strength=0.5,
                      shininess=40)
    floor = b.material("floor plate", (0.52, 0.54, 0.57, 1), normal=panel_normal, diffuse=steel, specular_strength=0.4,
                       shininess=32)
    for receiver in (wall, floor):
        b.gltf["materials"][receiver]["extras"]["blood"] = True
    ground = b.material("ground", (0.30, 0.31, 0.33, 1), specular_strength=0.1, shininess=8)

    half = WALL_WIDTH / 2
    # The wall, from its top edge down (the atlas's v grows downwards), facing +z.
    wall_mesh = grid(b, "wall", (-half, WALL_HEIGHT, 0.0), (WALL_WIDTH, 0, 0), (0, -WALL_HEIGHT, 0), (0.0, 0.0, 1.0),
                     (1.0, 0.0, 0.0), 0.5, (0.0, 0.0), (8, 6), wall)
    # The floor strip, from the wall's foot forwards, facing up; its atlas rows continue the wall's.
    floor_mesh = grid(b, "floor", (-half, 0.0, 0.0), (WALL_WIDTH, 0, 0), (0, 0, FLOOR_DEPTH), (0.0, 1.0, 0.0),
                      (1.0, 0.0, 0.0), 0.5, (0.0, WALL_HEIGHT / ATLAS_METRES), (8, 2), floor)
    ground_mesh = box_mesh(b, "ground", (10, 0.2, 6), ground, 0.25)
    b.node({"name": "wall", "mesh": wall_mesh})
    b.node({"name": "floor", "mesh": floor_mesh, "translation": [0, 0.002, 0]})
    b.node({"name": "ground", "mesh": ground_mesh, "translation": [0, -0.1, 2.0]})
    b.node({"name": "blood source", "translation": [0.3, 2.3, 1.7], "extras": {"blood_source": True}})
    sun_and_camera(b, [0, 1.7, 5.2], 0.1)
    return b.finish()


if __name__ == "__main__":
    out = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parents[2] / "assets/scenes/blood_wall.gltf"
    out.write_text(build())
    print(f"wrote {out}")
