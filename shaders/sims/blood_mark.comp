#version 460
// Recomputes every tile's moving and wet flags, and the whole display, from the amounts
// after the host wrote the field (the passes keep them current from then on). One
// workgroup per tile.
#include "blood_common.glsl"

layout(local_size_x = 16, local_size_y = 16) in;

shared uint tileMoving;
shared uint tileWet;

void main() {
    if (gl_LocalInvocationIndex == 0u) {
        tileMoving = 0u;
        tileWet = 0u;
    }
    barrier();
    const uvec2 texel = gl_WorkGroupID.xy * SW_BLOOD_TILE_SIZE + gl_LocalInvocationID.xy;
    if (insideGrid(texel)) {
        const uint index = texelIndex(texel);
        const Amount amount = loadAmount(index);
        writeDisplay(index, amount, loadStain(index));
        if (isMoving(amount)) atomicOr(tileMoving, 1u);
        if (isWet(amount)) atomicOr(tileWet, 1u);
    }
    barrier();
    if (gl_LocalInvocationIndex == 0u) {
        const uint tile = gl_WorkGroupID.y * pc.tilesX + gl_WorkGroupID.x;
        movingTiles[tile] = tileMoving;
        wetTiles[tile] = tileWet;
    }
}
