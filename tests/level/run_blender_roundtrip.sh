#!/bin/sh
# CTest level.blender_roundtrip: every shipped level survives Blender's import and
# re-export: the re-export loads into the same level (collision, entities, zones,
# emitters, lights: sw_level_summary) and the Khronos validator reports 0 errors on it.
# Exit 77 (SKIP_RETURN_CODE) only when Blender is not installed (ci/setup installs it).
# Usage: run_blender_roundtrip.sh SOURCE_ROOT SW_LEVEL_SUMMARY OUT_DIR
source_root="$1"
summary="$2"
out="$3"
if ! command -v blender >/dev/null 2>&1; then
    echo "SKIPPED: Blender is not installed (apt-get install blender python3-numpy)"
    exit 77
fi
mkdir -p "$out"
status=0
for level in "$source_root"/assets/levels/*.gltf; do
    name=$(basename "$level" .gltf)
    exported="$out/$name.gltf"
    rm -f "$exported"
    # A private home: Blender writes its user folders there.
    if ! HOME="$out/home" blender --background --factory-startup \
            --python "$source_root/tools/level/blender_roundtrip.py" -- "$level" "$exported" >"$out/$name.blender.log" 2>&1 ||
        [ ! -s "$exported" ]; then
        echo "$level: Blender's import and export failed (log: $out/$name.blender.log):"
        grep -E "Error|error" "$out/$name.blender.log" | tail -n 5
        status=1
        continue
    fi
    "$summary" "$level" >"$out/$name.original.txt" || { status=1; continue; }
    if ! "$summary" "$exported" >"$out/$name.reexported.txt"; then
        echo "$exported: Blender's re-export of $level does not load as a level"
        status=1
        continue
    fi
    if ! diff -u "$out/$name.original.txt" "$out/$name.reexported.txt" >"$out/$name.diff"; then
        echo "$level: Blender's re-export loads into a different level:"
        head -n 40 "$out/$name.diff"
        status=1
        continue
    fi
    node "$source_root/tools/level/validate_gltf.mjs" "$exported" >"$out/$name.validator.txt" 2>&1 || {
        echo "$exported: the glTF validator reports errors:"; tail -n 5 "$out/$name.validator.txt"; status=1; continue; }
    echo "$level: survives Blender's round trip ($(wc -l <"$out/$name.original.txt") things the game reads; $(tail -n 1 "$out/$name.validator.txt"))"
done
exit $status
