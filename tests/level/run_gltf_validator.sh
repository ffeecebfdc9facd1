#!/bin/sh
# CTest level.gltf_validator: the Khronos glTF validator must report 0 errors on every
# shipped level. Exit 77 (SKIP_RETURN_CODE) only when node is not installed at all; a
# missing validator package is a failure (install it: npm ci --prefix tools/level).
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
# shellcheck disable=SC2086 # the level paths have no spaces (they are ours)
exec node "$source_root/tools/level/validate_gltf.mjs" $levels
