#version 460
// Builds this substep's active-tile list: a tile is dispatched when it holds moving
// blood or borders (4-neighbour, or across a seam) a tile that does, because blood
// leaves a texel only along x or y. The host reset groupsX to 0 before this pass; the flux and gather
// passes are then dispatched indirectly with one workgroup per listed tile. The list's
// order depends on the atomics, the results do not: each tile's work is independent.
#include "blood_common.glsl"

layout(local_size_x = 64) in;

bool movingAt(int tx, int ty) {
    if (tx < 0 || ty < 0 || tx >= int(pc.tilesX) || ty >= int(pc.tilesY)) return false;
    return movingTiles[uint(ty) * pc.tilesX + uint(tx)] != 0u;
}

void main() {
    const uint tile = gl_GlobalInvocationID.x;
    if (tile >= pc.tilesX * pc.tilesY) return;
    const int tx = int(tile % pc.tilesX), ty = int(tile / pc.tilesX);
    bool dispatched = movingAt(tx, ty) || movingAt(tx - 1, ty) || movingAt(tx + 1, ty) || movingAt(tx, ty - 1) ||
                      movingAt(tx, ty + 1);
#ifdef HAS_SEAMS
    // And when a tile a seam joins it to moves: blood may arrive across the seam.
    const uvec4 joined = tileSeams[tile];
    for (uint k = 0u; k < 4u; ++k)
        if (joined[k] != 0u && movingTiles[joined[k] - 1u] != 0u) dispatched = true;
#endif
    activeTiles[tile] = dispatched ? 1u : 0u;
    if (dispatched) tileList[atomicAdd(groupsX, 1u)] = tile;
}
