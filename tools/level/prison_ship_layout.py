"""The prison ship level: rooms, collision boxes, entities, lights and camera zones.

Units are metres; the play plane is z = 0 with x to the right and y up (glTF's own axes).
The route, with the four directions it makes the player move:

    upper gantry  (y 6.6..13)  --right-->  door  --> shaft: DOWN
         ^ UP (red balconies)                          |
    cell block    (y 0..6.1)   <--LEFT-- spawn          v
                                          lower hold (y -8..-1): floor route or red catwalk
                                          --RIGHT--> drop DOWN into the engine room (y -14..-1)
                                          --UP the red balconies--> the exit on the far ledge

Player: 0.8 m wide, 1.8 m tall, a held jump rises 2.4 m, so red balconies sit 2.0-2.2 m
apart and walls that must not be jumped are taller than 2.4 m.
"""

# Depth (z extent) of the geometry: solids are thick so they read as walls and floors
# from the side camera; balconies stick out less; the hull sits behind the play plane.
SOLID_DEPTH = (-2.0, 2.0)
BALCONY_DEPTH = (-0.8, 0.8)
HULL_DEPTH = (-2.6, -2.0)

# name, min x, min y, max x, max y, look ("floor", "wall", "hazard")
SOLIDS = {
    "cell_block": [
        ("cell_block_floor", -1.0, -1.0, 33.0, 0.0, "floor"),
        ("cell_block_left_wall", -1.0, 0.0, 0.0, 14.0, "wall"),
        ("cell_block_right_wall", 32.0, -9.0, 33.0, 6.1, "wall"),  # also the shaft's left wall below
        ("cell_block_crates", 20.0, 0.0, 21.5, 1.2, "hazard"),      # low: jumpable, cover for the guard
    ],
    "upper_gantry": [
        ("upper_gantry_floor", 6.0, 6.1, 33.0, 6.6, "floor"),       # the gap x 0..6 is the way up
        ("upper_gantry_ceiling", -1.0, 13.0, 39.0, 14.0, "wall"),
        ("upper_gantry_pipes", 13.0, 6.6, 13.6, 7.8, "hazard"),
        ("upper_gantry_door_header", 32.0, 9.6, 33.0, 13.0, "wall"),
    ],
    "shaft": [
        ("shaft_right_wall", 38.0, -2.0, 39.0, 13.0, "wall"),
    ],
    "lower_hold": [
        ("lower_hold_floor", 32.0, -9.0, 59.0, -8.0, "floor"),
        ("lower_hold_ceiling", 39.0, -1.0, 81.0, 0.0, "wall"),
        ("lower_hold_crate", 50.0, -8.0, 51.2, -6.8, "hazard"),
        ("lower_hold_bulkhead", 53.0, -4.6, 54.0, -1.0, "wall"),    # breaks the long sight line
    ],
    "engine_room": [
        ("engine_room_floor", 58.0, -15.0, 81.0, -14.0, "floor"),
        ("engine_room_left_wall", 58.0, -14.0, 59.0, -9.0, "wall"),
        ("engine_room_right_wall", 80.0, -14.0, 81.0, 0.0, "wall"),
        ("engine_room_exit_ledge", 74.0, -11.0, 80.0, -8.0, "floor"),
        ("engine_room_exit_cover", 75.5, -8.0, 75.9, -6.8, "hazard"),
        ("engine_room_engine_block", 59.0, -14.0, 61.5, -12.6, "wall"),  # the drop from the hold lands on it
    ],
}

# Red one-way balconies: name, min x, max x, top y (0.2 m thick).
BALCONIES = {
    "cell_block": [
        ("cell_block_balcony_low", 5.5, 9.0, 2.2),
        ("cell_block_balcony_high", 0.5, 4.5, 4.4),
    ],
    "shaft": [
        ("shaft_ledge", 36.0, 38.0, 1.0),          # a detour mid-fall: shotgun on it
    ],
    "lower_hold": [
        ("lower_hold_catwalk_low", 40.0, 43.5, -5.8),
        ("lower_hold_catwalk_high", 45.0, 51.0, -3.8),  # the upper route, with the rifle
    ],
    "engine_room": [
        ("engine_room_balcony_low", 64.0, 68.0, -11.8),
        ("engine_room_balcony_high", 69.0, 73.0, -9.8),
    ],
}

# Room interiors: the hull panel behind them and the camera zone in front.
# name, min x, min y, max x, max y, zoom (1 = default framing, larger = closer)
ROOMS = [
    ("cell_block", 0.0, 0.0, 32.0, 6.6, 1.0),
    ("upper_gantry", 0.0, 6.6, 33.0, 13.0, 1.15),   # low ceiling: a tighter, claustrophobic camera
    ("shaft", 33.0, -8.0, 38.0, 13.0, 0.7),         # wide: the player sees where he falls
    ("lower_hold", 38.0, -8.0, 59.0, -1.0, 1.0),
    ("engine_room", 59.0, -14.0, 80.0, -1.0, 0.8),  # a big hall: see the rifle guard coming
]

# The blood field's atlas (docs/sims.md, "Surfaces"): each room's hull face, the wall
# behind the play plane, is one chart at this density; its top-left texel here. Charts
# must keep an uncovered texel between them, or blood would cross from one room's hull
# to the next (make_level.py checks).
BLOOD_ATLAS_SIZE = 512
BLOOD_TEXELS_PER_METRE = 12
BLOOD_ATLAS_CHARTS = {
    "cell_block": (0, 0),        # 32 x 6.6 m: 384 x 80 texels
    "upper_gantry": (0, 80),     # 33 x 6.4 m: 396 x 77
    "lower_hold": (0, 160),      # 21 x 7 m: 252 x 84
    "engine_room": (0, 248),     # 21 x 13 m: 252 x 156
    "shaft": (400, 0),           # 5 x 21 m: 60 x 252
}

PLAYER_SPAWN = ("cell_block", 28.0, 0.0)

# name, room, feet x, feet y, weapon, patrol offsets (metres from the feet), rounds dropped
ENEMIES = [
    ("guard_cell_block", "cell_block", 15.0, 0.0, "pistol", (-3.0, 3.0), 12),
    ("guard_upper_gantry", "upper_gantry", 21.0, 6.6, "smg", (-3.0, 3.0), 30),
    ("guard_lower_hold", "lower_hold", 47.0, -8.0, "shotgun", (-3.0, 2.0), 6),
    ("guard_engine_room", "engine_room", 78.0, -8.0, "rifle", (-1.0, 1.0), 5),
]

# name, room, centre x, centre y, kind, weapon, rounds
PICKUPS = [
    ("ammo_cell_block", "cell_block", 24.0, 0.5, "ammo", "pistol", 12),
    ("weapon_shaft_shotgun", "shaft", 37.0, 1.5, "weapon", "shotgun", 6),
    ("ammo_upper_gantry_smg", "upper_gantry", 30.0, 7.1, "ammo", "smg", 20),
    ("weapon_lower_hold_rifle", "lower_hold", 50.0, -3.3, "weapon", "rifle", 5),
    ("ammo_lower_hold_shotgun", "lower_hold", 56.0, -7.5, "ammo", "shotgun", 6),
    ("ammo_engine_room_pistol", "engine_room", 66.0, -11.3, "ammo", "pistol", 12),
]

# Checkpoints count forward in name order: name, room, trigger box (min x, min y, max x, max y).
CHECKPOINTS = [
    ("checkpoint_1_upper_gantry", "upper_gantry", 6.0, 6.6, 9.0, 8.6),
    ("checkpoint_2_lower_hold", "lower_hold", 39.0, -8.0, 41.0, -6.0),
    ("checkpoint_3_engine_room", "engine_room", 62.0, -14.0, 64.0, -12.0),
]

EXIT = ("exit", "engine_room", 78.5, -8.0, 80.0, -6.0)

# name, room, feet x, feet y, shields from ("left" or "right")
COVER = [
    ("cover_cell_block_crates", "cell_block", 19.4, 0.0, "right"),
    ("cover_upper_gantry_pipes", "upper_gantry", 14.1, 6.6, "left"),
    ("cover_lower_hold_crate", "lower_hold", 51.7, -8.0, "left"),
    ("cover_engine_room_exit", "engine_room", 76.4, -8.0, "left"),
]

# name, room, x, y, effect, particles per second
EMITTERS = [
    ("sparks_upper_gantry", "upper_gantry", 27.0, 12.8, "sparks", 20.0),
    ("steam_shaft", "shaft", 34.0, -7.9, "steam", 15.0),
    ("fire_engine_left", "engine_room", 59.8, -12.6, "fire", 40.0),
    ("fire_engine_right", "engine_room", 60.9, -12.6, "fire", 40.0),
]

# Point lights: name, room, x, y, z, colour, intensity (candela), range (m)
POINT_LIGHTS = [
    ("lamp_cell_block_left", "cell_block", 8.0, 5.6, 1.2, (0.85, 0.92, 1.0), 40.0, 14.0),
    ("lamp_cell_block_right", "cell_block", 24.0, 5.6, 1.2, (0.85, 0.92, 1.0), 40.0, 14.0),
    ("lamp_upper_gantry", "upper_gantry", 18.0, 12.4, 1.2, (0.85, 0.92, 1.0), 45.0, 16.0),
    ("lamp_shaft_warning", "shaft", 35.5, 3.0, 1.5, (1.0, 0.2, 0.1), 30.0, 12.0),
    ("lamp_lower_hold", "lower_hold", 46.0, -1.6, 1.2, (0.85, 0.92, 1.0), 40.0, 14.0),
    ("lamp_engine_fire", "engine_room", 60.5, -11.0, 1.5, (1.0, 0.55, 0.2), 60.0, 14.0),
    ("lamp_exit", "engine_room", 79.0, -5.5, 1.5, (0.2, 1.0, 0.4), 25.0, 8.0),
]

KILL_PLANE_Y = -25.0
