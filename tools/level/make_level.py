#!/usr/bin/env python3
"""Writes assets/levels/prison_ship.gltf, the Sweet Water level (format: docs/level-format.md).

    python3 tools/level/make_level.py [OUT.gltf]

Standard library only, and deterministic: the same bytes on every run, so a test can
check the committed file against a fresh build of it. The layout is data in
prison_ship_layout.py; the textures are procedural_textures.py; this file turns both
into glTF nodes: visible geometry, collision boxes, entities, lights and camera zones,
written by tools/common/gltf_writer.py.
"""
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))  # siblings, also when imported from elsewhere
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "common"))  # the glTF writer

import prison_ship_layout as layout  # noqa: E402
from gltf_writer import GltfWriter, MeshData  # noqa: E402
from procedural_textures import textures  # noqa: E402

GENERATOR = "sweetwater tools/level/make_level.py"


def make_materials(writer):
    t = {name: writer.texture(name, data) for name, data in textures()}
    m = {}
    m["floor"] = writer.material("floor grating", (1, 1, 1, 1), diffuse=t["grating_diffuse"],
                                 normal=t["grating_normal"], specular=t["grating_specular"], specular_strength=0.6,
                                 shininess=48.0)
    m["wall"] = writer.material("steel panel", (1, 1, 1, 1), diffuse=t["panel_diffuse"], normal=t["panel_normal"],
                                specular=t["panel_specular"], specular_strength=0.5, shininess=40.0)
    m["hull"] = writer.material("hull panel", (1, 1, 1, 1), diffuse=t["hull_diffuse"], normal=t["panel_normal"],
                                specular=t["panel_specular"], specular_strength=0.3, shininess=24.0)
    # The hull's face behind the play plane receives blood (docs/level-format.md).
    m["hull_blood"] = writer.material("hull panel, blood receiver", (1, 1, 1, 1), diffuse=t["hull_diffuse"],
                                      normal=t["panel_normal"], specular=t["panel_specular"], specular_strength=0.3,
                                      shininess=24.0)
    writer.gltf["materials"][m["hull_blood"]]["extras"]["blood"] = True
    m["red"] = writer.material("red balcony", (1, 1, 1, 1), diffuse=t["red_paint_diffuse"], normal=t["panel_normal"],
                               specular=t["panel_specular"], specular_strength=0.7, shininess=64.0)
    m["hazard"] = writer.material("hazard stripes", (1, 1, 1, 1), diffuse=t["hazard_diffuse"], normal=t["panel_normal"],
                                  specular_strength=0.4, shininess=32.0)
    m["pipe"] = writer.material("pipe", (0.42, 0.45, 0.5, 1), normal=t["grating_normal"], specular_strength=0.9,
                                shininess=96.0)
    m["lamp"] = writer.material("light strip", (0.9, 0.95, 1, 1), emissive=t["light_strip_emissive"],
                                emissive_factor=(1, 1, 1), specular_strength=0.0, shininess=8.0)
    m["exit"] = writer.material("exit sign", (0.1, 0.6, 0.2, 1), emissive=t["exit_sign_emissive"],
                                emissive_factor=(1, 1, 1), specular_strength=0.2, shininess=16.0)
    return m


def box_node(name, lo_x, lo_y, hi_x, hi_y, extras, half_depth=1.0):
    """A node whose box is its unit cube [-1, 1]^3 scaled and moved: Blender shows it as an
    Empty with display "Cube" of size 1, exactly the box the game uses."""
    return {"name": name, "translation": [(lo_x + hi_x) / 2, (lo_y + hi_y) / 2, 0.0],
            "scale": [(hi_x - lo_x) / 2, (hi_y - lo_y) / 2, half_depth], "extras": extras}


def point_node(name, x, y, extras, z=0.0):
    return {"name": name, "translation": [x, y, z], "extras": extras}


def room_geometry(writer, materials, room):
    """The visible meshes of one room: its solids and balconies, the hull behind, pipes, lamps."""
    name, lo_x, lo_y, hi_x, hi_y, _zoom = room
    parts = {key: MeshData() for key in materials}
    for _n, x0, y0, x1, y1, look in layout.SOLIDS.get(name, []):
        parts[look].add_box((x0, y0, layout.SOLID_DEPTH[0]), (x1, y1, layout.SOLID_DEPTH[1]))
    for _n, x0, x1, top in layout.BALCONIES.get(name, []):
        parts["red"].add_box((x0, top - 0.2, layout.BALCONY_DEPTH[0]), (x1, top, layout.BALCONY_DEPTH[1]))
    hull_lo, hull_hi = (lo_x, lo_y, layout.HULL_DEPTH[0]), (hi_x, hi_y, layout.HULL_DEPTH[1])
    parts["hull"].add_box(hull_lo, hull_hi, 0.25, skip_front=True)
    u0, v0 = layout.BLOOD_ATLAS_CHARTS[name]
    parts["hull_blood"].add_box(hull_lo, hull_hi, 0.25, only_front=True,
                                atlas=(u0, v0, layout.BLOOD_TEXELS_PER_METRE, layout.BLOOD_ATLAS_SIZE))
    # Two pipes along the back wall under the ceiling: industrial clutter that costs 20 triangles.
    for offset in (0.9, 1.35):
        parts["pipe"].add_box((lo_x, hi_y - offset - 0.25, -1.95), (hi_x, hi_y - offset, -1.7))
    for _n, light_room, x, y, _z, _c, _i, _r in layout.POINT_LIGHTS:
        if light_room == name:
            parts["lamp"].add_box((x - 0.8, y - 0.08, -1.95), (x + 0.8, y + 0.08, -1.8))
    if layout.EXIT[1] == name:
        _e, _r, x0, y0, x1, y1 = layout.EXIT
        parts["exit"].add_box((x0, y1 + 0.2, -1.95), (x1, y1 + 0.8, -1.8))
    primitives = [writer.primitive(materials[key], parts[key].indices, **parts[key].attributes())
                  for key in sorted(parts) if parts[key].indices]  # a look the room does not use has none
    return writer.mesh("geometry_" + name, primitives)


def in_room(entries, room, index=1):
    return [e for e in entries if e[index] == room]


def add_room(writer, materials, lights, room):
    name, lo_x, lo_y, hi_x, hi_y, zoom = room
    root = writer.node({"name": "room_" + name}, None)
    writer.node({"name": "geometry_" + name, "mesh": room_geometry(writer, materials, room)}, root)
    writer.node(box_node("camera_zone_" + name, lo_x, lo_y, hi_x, hi_y, {"entity": "camera_zone", "zoom": zoom}), root)
    for n, x0, y0, x1, y1, _look in layout.SOLIDS.get(name, []):
        writer.node(box_node(n, x0, y0, x1, y1, {"collision": "solid"}, 2.0), root)
    for n, x0, x1, top in layout.BALCONIES.get(name, []):
        writer.node(box_node(n, x0, top - 0.2, x1, top, {"collision": "one_way"}, 0.8), root)
    if layout.PLAYER_SPAWN[0] == name:
        writer.node(point_node("player_spawn", layout.PLAYER_SPAWN[1], layout.PLAYER_SPAWN[2],
                               {"entity": "player_spawn"}), root)
    for n, _r, x, y, weapon, patrol, drop in in_room(layout.ENEMIES, name):
        writer.node(point_node(n, x, y, {"entity": "enemy", "weapon": weapon, "patrol": list(patrol),
                                         "drop_ammo": drop}), root)
    for n, _r, x, y, item, weapon, rounds in in_room(layout.PICKUPS, name):
        writer.node(point_node(n, x, y, {"entity": "pickup", "item": item, "weapon": weapon, "rounds": rounds}), root)
    for n, _r, x0, y0, x1, y1 in in_room(layout.CHECKPOINTS, name):
        writer.node(box_node(n, x0, y0, x1, y1, {"entity": "checkpoint"}), root)
    if layout.EXIT[1] == name:
        n, _r, x0, y0, x1, y1 = layout.EXIT
        writer.node(box_node(n, x0, y0, x1, y1, {"entity": "exit"}), root)
    for n, _r, x, y, side in in_room(layout.COVER, name):
        writer.node(point_node(n, x, y, {"entity": "cover", "shields_from": side}), root)
    for n, _r, x, y, effect, rate in in_room(layout.EMITTERS, name):
        writer.node(point_node(n, x, y, {"entity": "emitter", "effect": effect, "rate": rate}), root)
    for n, _r, x, y, z, colour, intensity, reach in in_room(layout.POINT_LIGHTS, name):
        lights.append({"name": n, "type": "point", "color": list(colour), "intensity": intensity, "range": reach})
        # The range again in extras: Blender drops the light's own (docs/level-format.md).
        writer.node({"name": n, "translation": [x, y, z], "extras": {"light_range": reach},
                     "extensions": {"KHR_lights_punctual": {"light": len(lights) - 1}}}, root)


def rotation_x_then_y(pitch, yaw):
    """Quaternion (x, y, z, w) of a rotation by pitch about x, then yaw about y."""
    sp, cp, sy, cy = math.sin(pitch / 2), math.cos(pitch / 2), math.sin(yaw / 2), math.cos(yaw / 2)
    return [cy * sp, sy * cp, -sy * sp, cy * cp]


def covered_texels(metres):
    """Texels whose centres a chart of this length covers (the atlas rasterizer's rule)."""
    return math.ceil(metres * layout.BLOOD_TEXELS_PER_METRE - 0.5)


def check_blood_atlas():
    """Every room's hull chart inside the atlas, and an uncovered texel between any two.

    The field's flux crosses from a texel to its neighbour whatever chart it belongs to:
    two rooms' charts that touched would pass blood from one hull to the other. An
    uncovered texel has no flow, so blood reaching it stops there (it has run off the edge).
    """
    placed = []
    for name, lo_x, lo_y, hi_x, hi_y, _zoom in layout.ROOMS:
        u0, v0 = layout.BLOOD_ATLAS_CHARTS[name]
        u1 = u0 + covered_texels(hi_x - lo_x)  # one past the last covered texel
        v1 = v0 + covered_texels(hi_y - lo_y)
        assert u1 <= layout.BLOOD_ATLAS_SIZE and v1 <= layout.BLOOD_ATLAS_SIZE, f"{name}: its chart leaves the atlas"
        for other, (a0, b0, a1, b1) in placed:
            apart = u0 > a1 or a0 > u1 or v0 > b1 or b0 > v1
            assert apart, f"{name}: its chart touches or overlaps {other}'s (keep an uncovered texel between)"
        placed.append((name, (u0, v0, u1, v1)))


def build():
    check_blood_atlas()
    writer = GltfWriter(GENERATOR, scene_name="prison ship")
    materials = make_materials(writer)
    lights = [{"name": "ship_key_light", "type": "directional", "color": [0.8, 0.86, 1.0], "intensity": 1.2}]
    for room in layout.ROOMS:
        add_room(writer, materials, lights, room)
    ship = writer.node({"name": "ship"}, None)
    # A cold key light from above, front-left: glTF lights shine along their node's -Z,
    # so tilt -Z down and to the right; shadows fall down-right onto floors and walls.
    writer.node({"name": "ship_key_light", "rotation": rotation_x_then_y(-0.9, 0.35),
                 "extensions": {"KHR_lights_punctual": {"light": 0}}}, ship)
    writer.node(point_node("kill_plane", 40.0, layout.KILL_PLANE_Y, {"entity": "kill_plane"}), ship)
    # A camera for viewers (sweetwater view, Blender): the side view of the spawn room.
    writer.node({"name": "overview_camera", "camera": 0, "translation": [24.0, 3.5, 16.0]}, ship)
    writer.gltf["cameras"] = [{"name": "overview", "type": "perspective",
                               "perspective": {"yfov": 0.7, "znear": 0.1, "zfar": 200.0}}]
    writer.gltf["extensionsUsed"] = ["KHR_lights_punctual", "KHR_materials_specular"]
    writer.gltf["extensions"] = {"KHR_lights_punctual": {"lights": lights}}
    return writer.finish()


def main():
    default = Path(__file__).resolve().parents[2] / "assets/levels/prison_ship.gltf"
    out = Path(sys.argv[1]) if len(sys.argv) > 1 else default
    out.parent.mkdir(parents=True, exist_ok=True)
    text = build()
    out.write_bytes(text.encode("ascii"))  # bytes, so no platform newline translation
    print(f"wrote {out} ({len(text)} bytes)")


if __name__ == "__main__":
    main()
