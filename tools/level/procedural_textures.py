"""Procedural textures for the prison ship, as PNG bytes (standard library only).

Every texture is a pure function of the texel coordinates, so the bytes are the same on
every run and every machine. Sizes are powers of two and tile seamlessly (all patterns
repeat within the texture), because level geometry tiles them in world space.
"""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "common"))
from gltf_writer import clamp_byte, height_to_normal, png  # noqa: E402

SIZE = 64  # texels per side; at the game's camera distance more would not show


def noise(x, y, seed):
    """Cheap deterministic per-texel hash in 0..1 (no random module: its output may change)."""
    h = (x * 374761393 + y * 668265263 + seed * 2147483647) & 0xFFFFFFFF
    h = ((h ^ (h >> 13)) * 1274126177) & 0xFFFFFFFF
    return ((h ^ (h >> 16)) & 0xFFFF) / 65535.0


# Height fields (0 = recessed, 1 = raised) that the diffuse, normal and specular maps share,
# so dirt collects in the seams and highlights sit on the raised metal.

def grating_height(x, y):
    """Floor grating: bevelled bars every 8 texels with dark holes between."""
    u, v = x % 8, y % 8
    bar = min(u, 7 - u, v, 7 - v)
    return min(bar, 2) / 2.0


def panel_height(x, y):
    """Wall panel: a recessed seam around a square plate, four rivets."""
    u, v = x % 32, y % 32
    edge = min(u, 31 - u, v, 31 - v)
    rivet = any((u - cx) ** 2 + (v - cy) ** 2 < 4 for cx in (5, 26) for cy in (5, 26))
    return min(edge, 2) / 2.0 * 0.8 + (0.2 if rivet else 0.0)


def painted_metal(height, colour, seed, wear=0.12):
    """Diffuse map: a flat colour, darker in the seams, with a little grime noise."""
    def pixel(x, y):
        shade = 0.72 + 0.28 * height(x, y) - wear * noise(x, y, seed)
        return tuple(clamp_byte(c * shade) for c in colour) + (255,)
    return pixel


def specular_mask(height, raised, recessed, seed):
    """Specular strength (in RGB and alpha, as KHR_materials_specular reads alpha):
    raised metal shines, seams and grime do not."""
    def pixel(x, y):
        s = recessed + (raised - recessed) * height(x, y) - 0.1 * noise(x, y, seed)
        value = clamp_byte(max(0.0, s) * 255)
        return (value, value, value, value)
    return pixel


def light_strip(x, y):
    """Self-illumination: a bright tube across the middle with a soft falloff, and a dark frame."""
    distance = abs(y - SIZE / 2 + 0.5) / (SIZE / 2)
    light = max(0.0, 1.0 - distance * 3.0) ** 1.5
    return (clamp_byte(230 * light), clamp_byte(240 * light), clamp_byte(255 * light), 255)


def exit_sign(x, y):
    """Self-illumination for the exit: a green field with a right-pointing chevron."""
    u, v = x / SIZE, y / SIZE
    chevron = abs(v - 0.5) < 0.3 and abs((u - 0.3) - abs(v - 0.5)) < 0.12
    level = 1.0 if chevron else 0.35
    return (clamp_byte(20 * level), clamp_byte(255 * level), clamp_byte(90 * level), 255)


def hazard_stripes(x, y):
    """Diffuse: yellow and black diagonal stripes for ledges and the shaft's edge."""
    yellow = ((x + y) // 8) % 2 == 0
    grime = 0.9 - 0.15 * noise(x, y, 7)
    colour = (235, 190, 20) if yellow else (30, 30, 32)
    return tuple(clamp_byte(c * grime) for c in colour) + (255,)


def textures():
    """name -> PNG bytes, in a fixed order."""
    steel = (150, 156, 164)      # cool neutral grey: the ship
    dark_steel = (92, 97, 106)   # the hull behind the play plane, darker so the plane reads
    red = (215, 38, 30)          # bright primary: what invites a jump
    return [
        ("panel_diffuse", png(SIZE, SIZE, painted_metal(panel_height, steel, 1))),
        ("panel_normal", png(SIZE, SIZE, height_to_normal(panel_height, SIZE))),
        ("panel_specular", png(SIZE, SIZE, specular_mask(panel_height, 0.8, 0.2, 2))),
        ("hull_diffuse", png(SIZE, SIZE, painted_metal(panel_height, dark_steel, 3, wear=0.2))),
        ("grating_diffuse", png(SIZE, SIZE, painted_metal(grating_height, steel, 4, wear=0.2))),
        ("grating_normal", png(SIZE, SIZE, height_to_normal(grating_height, SIZE, 3.0))),
        ("grating_specular", png(SIZE, SIZE, specular_mask(grating_height, 0.9, 0.05, 5))),
        ("red_paint_diffuse", png(SIZE, SIZE, painted_metal(panel_height, red, 6, wear=0.08))),
        ("hazard_diffuse", png(SIZE, SIZE, hazard_stripes)),
        ("light_strip_emissive", png(SIZE, SIZE, light_strip)),
        ("exit_sign_emissive", png(SIZE, SIZE, exit_sign)),
    ]
