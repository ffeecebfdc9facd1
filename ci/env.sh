# Sourced by the ci scripts: a private XDG_RUNTIME_DIR for the Vulkan loader, and the build folder.
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-}"
if [ -z "$XDG_RUNTIME_DIR" ] || [ ! -d "$XDG_RUNTIME_DIR" ] || [ ! -w "$XDG_RUNTIME_DIR" ]; then
  export XDG_RUNTIME_DIR="${TMPDIR:-/tmp}/sweetwater-runtime-$(id -u)"
  mkdir -p "$XDG_RUNTIME_DIR"
  chmod 700 "$XDG_RUNTIME_DIR"
fi
SW_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
SW_BUILD="${SW_BUILD:-$SW_ROOT/build}"
SW_JOBS="${SW_JOBS:-$(nproc)}"
