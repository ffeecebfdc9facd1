"""Blender's round trip of a level: import the glTF, export it again, as an artist
re-saving the level would. Run headless:
    blender --background --factory-startup --python tools/level/blender_roundtrip.py -- IN.gltf OUT.gltf
Node extras travel as custom properties, KHR_lights_punctual as Blender lights."""
import sys

import bpy
import numpy

# Debian 12's Blender 3.4 glTF add-on still says numpy.bool, an alias numpy 1.24 removed
# (the add-on fails on every mesh): give it back its old meaning, the builtin.
if not hasattr(numpy, "bool"):
    numpy.bool = bool


def main():
    args = sys.argv[sys.argv.index("--") + 1:]
    if len(args) != 2:
        raise SystemExit("usage: blender -b -P blender_roundtrip.py -- IN.gltf OUT.gltf")
    source, target = args
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.import_scene.gltf(filepath=source)
    bpy.ops.export_scene.gltf(filepath=target, export_format="GLTF_EMBEDDED", export_extras=True,
                              export_lights=True, export_cameras=True, export_yup=True,
                              export_apply=False)
    print(f"blender_roundtrip: {source} -> {target}")


main()
