#!/bin/sh
# CTest build.one-tinygltf: no program defines tinygltf itself. Our code only includes
# tinygltf's header and calls Debian's libtinygltf; a strong tinygltf symbol inside a
# program means libdraco.a's own tinygltf (another build, another TinyGLTF layout) was
# linked in place of it, which crashes the loader (renderer/scene/CMakeLists.txt).
#   one_tinygltf.sh PROGRAM...
status=0
[ "$#" -gt 0 ] || { echo "FAIL: no programs given" >&2; exit 1; }
for program in "$@"; do
  if ! symbols=$(nm -C "$program"); then
    echo "FAIL: cannot read the symbols of $program" >&2
    status=1
    continue
  fi
  count=$(printf '%s\n' "$symbols" | grep -c ' T tinygltf::')
  if [ "$count" -ne 0 ]; then
    echo "FAIL: $program defines $count tinygltf functions (libdraco's copy); list TinyGLTF::TinyGLTF before draco" >&2
    status=1
  fi
done
[ "$status" -eq 0 ] && echo "ok: $# programs link Debian's tinygltf only"
exit "$status"
