#!/bin/sh
# CTest level.gltf_validator: the Khronos glTF validator must report 0 errors on every
# shipped level (assets/levels, at least one required) and every shipped character
# (assets/characters/*.gltf, see docs/characters.md), and the test scenes
# (assets/scenes/*.gltf). Exit 77 (SKIP_RETURN_CODE) only
# when node is not installed at all; a missing validator package is a failure (install
# it: npm ci --prefix tools/level).
source_root="$1"
if ! command -v node >/dev/null 2>&1; then
    echo "SKIPPED: node is not installed, so the glTF validator cannot run (apt-get install nodejs npm)"
    exit 77
fi
set -- "$source_root"/assets/levels/*.gltf "$source_root"/assets/levels/*.glb
levels=""
for level in "$@"; do [ -e "$level" ] && levels="$levels $level"; done
if [ -z "$levels" ]; then
    echo "no levels found under $source_root/assets/levels"
    exit 1
fi
set -- "$source_root"/assets/characters/*.gltf
characters=""
for character in "$@"; do [ -e "$character" ] && characters="$characters $character"; done
set -- "$source_root"/assets/scenes/*.gltf
scenes=""
for scene in "$@"; do [ -e "$scene" ] && scenes="$scenes $scene"; done
# shellcheck disable=SC2086 # the asset paths have no spaces (they are ours)
exec node "$source_root/tools/level/validate_gltf.mjs" $levels $characters $scenes
