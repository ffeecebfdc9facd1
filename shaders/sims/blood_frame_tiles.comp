#version 460
// Lists the tiles a once-a-frame pass visits: with LIST_DIRTY, the tiles whose amounts
// changed since the display was written (clearing the mark); otherwise the tiles that
// hold wet blood, for drying. The host reset frameGroupsX to 0 before it; the pass is
// then dispatched indirectly over the list.
#include "blood_common.glsl"

layout(local_size_x = 64) in;

void main() {
    const uint tile = gl_GlobalInvocationID.x;
    if (tile >= pc.tilesX * pc.tilesY) return;
#ifdef LIST_DIRTY
    if (dirtyTiles[tile] == 0u) return;
    dirtyTiles[tile] = 0u;
#else
    if (wetTiles[tile] == 0u) return;
#endif
    frameList[atomicAdd(frameGroupsX, 1u)] = tile;
}
