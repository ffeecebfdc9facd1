#!/usr/bin/env python3
"""Writes assets/characters/prisoner.gltf and guard.gltf: two skinned, animated box
characters for Sweet Water (conventions: docs/characters.md).

    python3 tools/characters/make_characters.py [OUT_DIR | OUT/prisoner.gltf | OUT/guard.gltf]

With no argument both files go to assets/characters/. A directory gets both files; a
path whose name ends in prisoner.gltf or guard.gltf gets that one character (so a
"regenerate and compare" test can write regenerated_prisoner.gltf).

Standard library only, and deterministic: the same bytes on every run (sorted JSON keys,
floats rounded before they are written or packed, no timestamps). Everything is embedded
in the .gltf as a data URI, as in the level files (tools/common/gltf_writer.py writes
both).

Conventions: metres, +Y up, feet on y = 0, the character faces +X, its right arm (gun
arm) is on +Z (toward the side camera). The bind pose stands straight with the arms down
at the sides; every joint's rest rotation is identity, so a rotation about Z swings a
limb forward (+) or back (-) in the X-Y plane the camera sees.
"""
import math
import sys
from pathlib import Path

sys.dont_write_bytecode = True  # leave no __pycache__ in tools/common
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "common"))

from gltf_writer import UNSIGNED_SHORT, GltfWriter, box_quads  # noqa: E402

GENERATOR = "sweetwater tools/characters/make_characters.py"

# ---------------------------------------------------------------------------------------
# The skeleton: (name, parent, bind-pose world position). The order is the skin's joint
# order; the C++ side relies on these names and indices.
JOINTS = [
    ("hips", None, (0.0, 0.95, 0.0)),
    ("spine", "hips", (0.0, 1.05, 0.0)),
    ("chest", "spine", (0.0, 1.22, 0.0)),
    ("head", "chest", (0.0, 1.50, 0.0)),
    ("upper_arm_l", "chest", (0.0, 1.44, -0.215)),
    ("lower_arm_l", "upper_arm_l", (0.0, 1.15, -0.215)),
    ("upper_arm_r", "chest", (0.0, 1.44, 0.215)),
    ("lower_arm_r", "upper_arm_r", (0.0, 1.15, 0.215)),
    ("upper_leg_l", "hips", (0.0, 0.90, -0.09)),
    ("lower_leg_l", "upper_leg_l", (0.0, 0.49, -0.09)),
    ("foot_l", "lower_leg_l", (0.0, 0.08, -0.09)),
    ("upper_leg_r", "hips", (0.0, 0.90, 0.09)),
    ("lower_leg_r", "upper_leg_r", (0.0, 0.49, 0.09)),
    ("foot_r", "lower_leg_r", (0.0, 0.08, 0.09)),
    ("gun", "lower_arm_r", (0.0, 0.87, 0.215)),
]
JOINT_INDEX = {name: i for i, (name, _p, _w) in enumerate(JOINTS)}
WORLD = {name: pos for name, _p, pos in JOINTS}
PARENT = {name: parent for name, parent, _w in JOINTS}
BODY_JOINTS = [name for name, _p, _w in JOINTS]
UPPER_BODY = ["chest", "upper_arm_l", "lower_arm_l", "upper_arm_r", "lower_arm_r", "gun"]
THIGH = WORLD["upper_leg_l"][1] - WORLD["lower_leg_l"][1]  # 0.41
SHIN = WORLD["lower_leg_l"][1] - WORLD["foot_l"][1]  # 0.41
HIP_BELOW_HIPS = WORLD["hips"][1] - WORLD["upper_leg_l"][1]  # 0.05
ANKLE_HEIGHT = WORLD["foot_l"][1]


def local_translation(name):
    parent = PARENT[name]
    if parent is None:
        return WORLD[name]
    return tuple(a - b for a, b in zip(WORLD[name], WORLD[parent]))


# ---------------------------------------------------------------------------------------
# The look: boxes in bind-pose world space, each rigid on one bone. Material keys index
# MATERIAL_ORDER, the same for both characters (0 cloth, 1 skin, 2 dark).
MATERIAL_ORDER = ["cloth", "skin", "dark"]
SKIN_COLOUR = (0.80, 0.62, 0.50, 1.0)
DARK_COLOUR = (0.12, 0.12, 0.13, 1.0)


def side_boxes(z_sign):
    """The limb boxes of one side (z_sign -1 left, +1 right), as (bone, material, lo, hi)."""
    s = "l" if z_sign < 0 else "r"

    def z(a, b):  # a z range given for the right side, mirrored for the left
        return (a, b) if z_sign > 0 else (-b, -a)

    boxes = []
    az0, az1 = z(0.175, 0.255)
    boxes.append(("upper_arm_" + s, "cloth", (-0.045, 1.15, az0), (0.045, 1.47, az1)))
    az0, az1 = z(0.180, 0.250)
    boxes.append(("lower_arm_" + s, "cloth", (-0.040, 0.91, az0), (0.040, 1.16, az1)))
    az0, az1 = z(0.185, 0.245)
    boxes.append(("lower_arm_" + s, "skin", (-0.035, 0.82, az0), (0.045, 0.91, az1)))
    lz0, lz1 = z(0.020, 0.160)
    boxes.append(("upper_leg_" + s, "cloth", (-0.070, 0.48, lz0), (0.070, 0.92, lz1)))
    lz0, lz1 = z(0.030, 0.150)
    boxes.append(("lower_leg_" + s, "cloth", (-0.060, 0.20, lz0), (0.060, 0.49, lz1)))
    lz0, lz1 = z(0.025, 0.155)
    boxes.append(("lower_leg_" + s, "dark", (-0.065, 0.07, lz0), (0.065, 0.20, lz1)))  # boot top
    boxes.append(("foot_" + s, "dark", (-0.065, 0.0, lz0), (0.170, 0.08, lz1)))  # boot, toes +X
    return boxes


GUN_BOXES = [("gun", "dark", (-0.030, 0.88, 0.215), (0.220, 0.94, 0.255)),  # slide and barrel
             ("gun", "dark", (-0.020, 0.80, 0.220), (0.030, 0.89, 0.250))]  # grip, in the hand

BODY_BOXES = [
    ("hips", "cloth", (-0.110, 0.84, -0.170), (0.110, 1.05, 0.170)),  # pelvis
    ("spine", "cloth", (-0.100, 1.03, -0.160), (0.100, 1.24, 0.160)),  # belly
    ("chest", "cloth", (-0.120, 1.22, -0.170), (0.120, 1.50, 0.170)),  # chest and shoulders
    ("head", "skin", (-0.040, 1.48, -0.050), (0.040, 1.58, 0.050)),  # neck
]

CHARACTERS = {
    "prisoner": {
        "colours": {"cloth": (0.85, 0.38, 0.08, 1.0), "skin": SKIN_COLOUR, "dark": DARK_COLOUR},
        "names": {"cloth": "prisoner suit", "skin": "skin", "dark": "boots and gun"},
        "boxes": BODY_BOXES + side_boxes(-1) + side_boxes(1) + GUN_BOXES + [
            ("head", "skin", (-0.100, 1.56, -0.100), (0.120, 1.78, 0.100)),  # head
            ("head", "dark", (-0.110, 1.73, -0.105), (0.090, 1.80, 0.105)),  # cropped hair
        ],
    },
    "guard": {
        "colours": {"cloth": (0.18, 0.24, 0.38, 1.0), "skin": SKIN_COLOUR, "dark": DARK_COLOUR},
        "names": {"cloth": "guard uniform", "skin": "skin", "dark": "helmet, boots and gun"},
        "boxes": BODY_BOXES + side_boxes(-1) + side_boxes(1) + GUN_BOXES + [
            ("head", "skin", (-0.100, 1.56, -0.100), (0.120, 1.76, 0.100)),  # head
            ("head", "dark", (-0.120, 1.70, -0.120), (0.140, 1.80, 0.120)),  # helmet
            ("head", "dark", (0.140, 1.70, -0.110), (0.190, 1.73, 0.110)),  # helmet brim, front
            ("hips", "dark", (-0.115, 0.98, -0.175), (0.115, 1.03, 0.175)),  # belt
        ],
    },
}


# ---------------------------------------------------------------------------------------
# Quaternions (x, y, z, w) and the clips.
def quat_mul(a, b):
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return (aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz)


def rot(z_deg=0.0, x_deg=0.0):
    """A rotation by x_deg about X (limb in or out of the picture plane), then z_deg about Z
    (forward + / back - in the side view)."""
    hz, hx = math.radians(z_deg) / 2, math.radians(x_deg) / 2
    return quat_mul((0.0, 0.0, math.sin(hz), math.cos(hz)), (math.sin(hx), 0.0, 0.0, math.cos(hx)))


def clean_quat(q):
    """Rounded (so libm differences in the last bits cannot change the file), then unit
    length (sqrt is exact in IEEE arithmetic), positive w for a stable sign."""
    q = [round(c, 7) + 0.0 for c in q]
    n = math.sqrt(sum(c * c for c in q))
    q = [c / n for c in q]
    if q[3] < 0:
        q = [-c for c in q]
    return tuple(q)


def smoothstep(x):
    x = min(max(x, 0.0), 1.0)
    return x * x * (3 - 2 * x)


def leg_ik(hip, ankle):
    """Thigh and knee angles (degrees, about Z) that put the ankle at `ankle` (x, y) from a
    hip joint at `hip`, the knee bending forward; and the foot angle that keeps it flat."""
    dx, dy = ankle[0] - hip[0], ankle[1] - hip[1]
    reach = min(math.hypot(dx, dy), THIGH + SHIN - 1e-6)
    cos_knee = (reach * reach - THIGH * THIGH - SHIN * SHIN) / (2 * THIGH * SHIN)
    knee = -math.acos(max(-1.0, min(1.0, cos_knee)))
    thigh = math.atan2(dx, -dy) - math.atan2(SHIN * math.sin(knee), THIGH + SHIN * math.cos(knee))
    return math.degrees(thigh), math.degrees(knee), -math.degrees(thigh + knee)


REST_HIPS = WORLD["hips"]


def idle_pose(t):
    breath = math.sin(2 * math.pi * t / 2.0)
    return {"spine": rot(-1.0 * breath), "chest": rot(1.5 * breath), "head": rot(-1.0 * breath),
            "upper_arm_l": rot(2.0 + 1.5 * breath, 3), "lower_arm_l": rot(6.0),
            "upper_arm_r": rot(2.0 + 1.5 * breath, -3), "lower_arm_r": rot(6.0),
            "gun": rot(-(0.5 * breath + 2.0 + 1.5 * breath + 6.0))}, REST_HIPS  # barrel level


def run_pose(t):
    phase = 2 * math.pi * t / 0.8
    swing = math.sin(phase)
    pose = {"spine": rot(-6.0), "chest": rot(-4.0 + 1.5 * math.cos(2 * phase)), "head": rot(8.0),
            "upper_arm_l": rot(-30.0 * swing), "lower_arm_l": rot(55.0 - 10.0 * swing),
            "upper_arm_r": rot(30.0 * swing), "lower_arm_r": rot(55.0 + 10.0 * swing),
            "gun": rot(-(30.0 * swing + 55.0 + 10.0 * swing) + 20.0)}  # barrel ahead, a little up
    for side, sign in (("l", 1.0), ("r", -1.0)):
        s = sign * swing  # +1: this leg is forward
        forward_speed = sign * math.cos(phase)  # > 0 while the leg swings through
        thigh = 35.0 * s
        knee = -(12.0 + 60.0 * max(0.0, forward_speed) ** 1.5 + 8.0 * max(0.0, -s))
        foot = -0.4 * (thigh + knee) + 10.0 * max(0.0, -s)
        pose["upper_leg_" + side], pose["lower_leg_" + side], pose["foot_" + side] = rot(thigh), rot(knee), rot(foot)
    hips = (REST_HIPS[0], 0.92 + 0.04 * math.cos(2 * phase), REST_HIPS[2])
    return pose, hips


def jump_pose(t):
    s = smoothstep(t / 0.4)
    pose = {"spine": rot(-6.0 * s), "chest": rot(-4.0 * s), "head": rot(6.0 * s),
            "upper_arm_l": rot(55.0 * s, 8 * s), "lower_arm_l": rot(35.0 * s),
            "upper_arm_r": rot(40.0 * s, -8 * s), "lower_arm_r": rot(30.0 * s), "gun": rot(-60.0 * s)}
    for side, lead in (("l", 1.0), ("r", 0.85)):
        thigh, knee = 70.0 * s * lead, -105.0 * s * lead
        pose["upper_leg_" + side], pose["lower_leg_" + side] = rot(thigh), rot(knee)
        pose["foot_" + side] = rot(-0.5 * (thigh + knee) + 15.0 * s)
    return pose, REST_HIPS


CROUCH_HIPS_Y = 0.55


def crouch_pose(t):
    breath = math.sin(2 * math.pi * t / 1.0)
    hips = (REST_HIPS[0], CROUCH_HIPS_Y, REST_HIPS[2])
    pose = {"spine": rot(-14.0), "chest": rot(-6.0 + 1.5 * breath), "head": rot(14.0),
            "upper_arm_l": rot(28.0 + 1.0 * breath, 4), "lower_arm_l": rot(30.0),
            "upper_arm_r": rot(22.0 + 1.0 * breath, -4), "lower_arm_r": rot(30.0), "gun": rot(-32.0)}
    hip = (hips[0], hips[1] - HIP_BELOW_HIPS)
    for side, foot_x in (("l", 0.10), ("r", -0.06)):  # feet a little apart in the side view
        thigh, knee, foot = leg_ik(hip, (foot_x, ANKLE_HEIGHT))
        pose["upper_leg_" + side], pose["lower_leg_" + side], pose["foot_" + side] = rot(thigh), rot(knee), rot(foot)
    return pose, hips


def fire_pose(t):
    # kick = 0 is the aim pose (also reload's first and last key): the right arm straight
    # ahead at shoulder height, the gun level along +X, the left hand under the gun.
    # Recoil: a kick that peaks at 0.05 s and has settled back to the aim by 0.3 s.
    kick = {0.0: 0.0, 0.05: 1.0, 0.1: 0.55, 0.15: 0.28, 0.2: 0.1, 0.3: 0.0}[t]
    pose = {"chest": rot(3.0 * kick), "upper_arm_r": rot(90.0 + 6.0 * kick), "lower_arm_r": rot(4.0 * kick),
            "gun": rot(-90.0 + 8.0 * kick), "upper_arm_l": rot(72.0 + 5.0 * kick, -8), "lower_arm_l": rot(22.0 + 3.0 * kick)}
    return pose, None


def reload_pose(t):
    # From the aim the right arm comes down and in, the left hand goes to the gun (0.4 s),
    # slaps the magazine home (0.6 s) and both return to the aim by 1.0 s.
    down = {0.0: 0.0, 0.2: 0.75, 0.4: 1.0, 0.5: 1.0, 0.6: 1.0, 0.8: 0.55, 1.0: 0.0}[t]
    left = {0.0: 0.0, 0.2: 0.35, 0.4: 1.0, 0.5: 0.9, 0.6: 1.15, 0.8: 0.4, 1.0: 0.0}[t]
    pose = {"chest": rot(-4.0 * down),
            "upper_arm_r": rot(90.0 - 85.0 * down, 12.0 * down), "lower_arm_r": rot(105.0 * down),
            "gun": rot(-90.0),  # so the gun tilts up 20 degrees in front of the chest
            "upper_arm_l": rot(72.0 - 47.0 * left, -8.0 - 20.0 * left), "lower_arm_l": rot(22.0 + 68.0 * left)}
    return pose, None


def frange(duration, step):
    count = int(round(duration / step))
    return [round(i * step, 6) for i in range(count + 1)]


# (name, duration, key times, pose function, joints with channels, loop). Fire and
# reload are one-shots, but start and end on the same (aim) pose too.
CLIPS = [
    ("idle", 2.0, frange(2.0, 0.25), idle_pose, BODY_JOINTS, True),
    ("run", 0.8, frange(0.8, 0.1), run_pose, BODY_JOINTS, True),
    ("jump", 0.6, frange(0.6, 0.1), jump_pose, BODY_JOINTS, False),
    ("crouch", 1.0, frange(1.0, 0.25), crouch_pose, BODY_JOINTS, True),
    ("fire", 0.3, [0.0, 0.05, 0.1, 0.15, 0.2, 0.3], fire_pose, UPPER_BODY, False),
    ("reload", 1.0, [0.0, 0.2, 0.4, 0.5, 0.6, 0.8, 1.0], reload_pose, UPPER_BODY, False),
]


def sample_clip(duration, times, pose_fn, joints, loop):
    """Keys per joint ({joint: [quat]}) and the hips translation keys (or None)."""
    rotations = {j: [] for j in joints}
    translations = []
    for t in times:
        pose, hips = pose_fn(t)
        for j in joints:
            rotations[j].append(clean_quat(pose.get(j, (0.0, 0.0, 0.0, 1.0))))
        if hips is not None:
            translations.append(tuple(round(c, 6) + 0.0 for c in hips))
    if loop:  # the last key is exactly the first (the pose functions are periodic)
        for keys in rotations.values():
            keys[-1] = keys[0]
        if translations:
            translations[-1] = translations[0]
    return rotations, (translations or None)


# ---------------------------------------------------------------------------------------
# The glTF document.
def box_vertices(lo, hi):
    """24 vertices (4 per face, outward normals, UV 0..1 per face) and 12 CCW triangles."""
    verts, tris = [], []
    for n, _t, _b, corners in box_quads(lo, hi):
        base = len(verts)
        for p, du, dv in corners:
            p = tuple(round(c, 6) + 0.0 for c in p)
            verts.append((p, tuple(float(c) for c in n), ((du + 1) / 2, (1 - dv) / 2)))
        tris += [base, base + 1, base + 2, base, base + 2, base + 3]
    return verts, tris


def build(name):
    spec = CHARACTERS[name]
    doc = GltfWriter(GENERATOR, scene_name=name)
    for key in MATERIAL_ORDER:
        doc.material(spec["names"][key], spec["colours"][key], specular_strength=0.3, shininess=24.0, roughness=0.7)

    primitives = []
    for material, key in enumerate(MATERIAL_ORDER):
        positions, normals, uvs, joints, weights, indices = [], [], [], [], [], []
        for bone, look, lo, hi in spec["boxes"]:
            if look != key:
                continue
            verts, tris = box_vertices(lo, hi)
            indices += [len(positions) + i for i in tris]
            for p, n, uv in verts:
                positions.append(p)
                normals.append(n)
                uvs.append(uv)
                joints.append((JOINT_INDEX[bone], 0, 0, 0))
                weights.append((1.0, 0.0, 0.0, 0.0))
        if not indices:
            continue
        assert len(positions) <= 65535
        primitives.append(doc.primitive(material, indices, UNSIGNED_SHORT, POSITION=positions, NORMAL=normals,
                                        TEXCOORD_0=uvs, JOINTS_0=joints, WEIGHTS_0=weights))
    body_mesh = doc.mesh(name + "_body", primitives)

    # Nodes: 0 "character" (the skeleton's root), 1..15 the joints in skin order, 16
    # "body", a second scene root: a skinned mesh ignores its node's transform, so glTF
    # asks that it have no parent.
    root = doc.node({"name": "character"})
    for joint, parent, _w in JOINTS:
        doc.node({"name": joint, "translation": list(local_translation(joint))},
                 root if parent is None else root + 1 + JOINT_INDEX[parent])
    doc.node({"name": "body", "mesh": body_mesh, "skin": 0})

    # Every joint's bind rotation is identity, so its inverse bind matrix is a translation
    # by minus its world position (column-major mat4).
    ibm = []
    for joint, _p, (x, y, z) in JOINTS:
        ibm += [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, -x + 0.0, -y + 0.0, -z + 0.0, 1.0]
    doc.gltf["skins"] = [{"name": name + "_skin", "joints": [root + 1 + i for i in range(len(JOINTS))],
                          "skeleton": root + 1 + JOINT_INDEX["hips"], "inverseBindMatrices": doc.accessor(ibm, "MAT4")}]

    doc.gltf["animations"] = []
    for clip, duration, times, pose_fn, clip_joints, loop in CLIPS:
        assert times[0] == 0.0 and abs(times[-1] - duration) < 1e-9
        rotations, translations = sample_clip(duration, times, pose_fn, clip_joints, loop)
        if clip in ("fire", "reload"):  # both begin and end on the aim pose
            aim = {j: clean_quat(q) for j, q in fire_pose(0.0)[0].items()}
            assert all(rotations[j][0] == rotations[j][-1] == aim[j] for j in clip_joints), clip
        inputs = {}  # key count -> input accessor; a constant channel has just 2 keys

        def input_for(count):
            if count not in inputs:
                keys = times if count == len(times) else [0.0, duration]
                inputs[count] = doc.accessor(keys, "SCALAR", minmax=True, animation=True)
            return inputs[count]

        samplers, channels = [], []

        def channel(joint, path, keys, kind):
            if all(k == keys[0] for k in keys):
                keys = [keys[0], keys[0]]
            samplers.append({"input": input_for(len(keys)), "output": doc.accessor(keys, kind, animation=True), "interpolation": "LINEAR"})
            channels.append({"sampler": len(samplers) - 1, "target": {"node": root + 1 + JOINT_INDEX[joint], "path": path}})

        if translations:
            channel("hips", "translation", translations, "VEC3")
        for joint in clip_joints:
            channel(joint, "rotation", rotations[joint], "VEC4")
        doc.gltf["animations"].append({"name": clip, "samplers": samplers, "channels": channels,
                                       "extras": {"loop": loop, "duration": duration}})

    return doc.finish()


def main():
    default = Path(__file__).resolve().parents[2] / "assets/characters"
    out = Path(sys.argv[1]) if len(sys.argv) > 1 else default
    if out.suffix == ".gltf":
        names = [n for n in CHARACTERS if out.name.endswith(n + ".gltf")]
        if not names:
            sys.exit(f"make_characters: {out.name} names no character (want *prisoner.gltf or *guard.gltf)")
        targets = [(names[0], out)]
    else:
        targets = [(n, out / (n + ".gltf")) for n in CHARACTERS]
    for name, path in targets:
        path.parent.mkdir(parents=True, exist_ok=True)
        text = build(name)
        path.write_bytes(text.encode("ascii"))  # bytes, so no platform newline translation
        print(f"wrote {path} ({len(text)} bytes)")


if __name__ == "__main__":
    main()
