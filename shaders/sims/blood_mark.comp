#version 460
// Recomputes every tile's moving flag from the amounts, after the host wrote the field
// (the gather pass keeps the flags current from then on). One workgroup per tile.
#include "blood_common.glsl"

layout(local_size_x = 16, local_size_y = 16) in;

shared uint tileMoving;

void main() {
    if (gl_LocalInvocationIndex == 0u) tileMoving = 0u;
    barrier();
    const uvec2 texel = gl_WorkGroupID.xy * SW_BLOOD_TILE_SIZE + gl_LocalInvocationID.xy;
    if (insideGrid(texel) && isMoving(amounts[texelIndex(texel)])) atomicOr(tileMoving, 1u);
    barrier();
    if (gl_LocalInvocationIndex == 0u) movingTiles[gl_WorkGroupID.y * pc.tilesX + gl_WorkGroupID.x] = tileMoving;
}
