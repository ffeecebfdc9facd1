#version 460
// Drying, once per frame over the wet tiles: each texel moves part of its wet blood into
// its stain, the frame's fraction (1 - exp(-rate * dt)) in 0.32 fixed point, rounded
// half up; a texel below SW_BLOOD_DRY_ALL_BELOW dries out whole, so drying ends. What
// leaves the wet field is exactly what enters the stain. The CPU mirror is dryFixed()
// in renderer/sims/blood_scheme.cpp.
#include "blood_common.glsl"

layout(local_size_x = 16, local_size_y = 16) in;

shared uint tileWet;

void main() {
    if (gl_LocalInvocationIndex == 0u) tileWet = 0u;
    barrier();
    const uvec2 texel = frameListedTexel();
    if (insideGrid(texel)) {
        const uint index = texelIndex(texel);
        Amount wet = loadAmount(index);
        Amount stain = loadStain(index);
#ifdef BLOOD_STORAGE_FLOAT
        const float limit = float(SW_BLOOD_STAIN_LIMIT) / SW_BLOOD_FIXED_ONE;
        const float allBelow = float(SW_BLOOD_DRY_ALL_BELOW) / SW_BLOOD_FIXED_ONE;
        precise float dried = wet < allBelow ? wet : wet * (float(pc.dryFraction32) * (1.0 / 4294967296.0));
#else
        const uint limit = SW_BLOOD_STAIN_LIMIT;
        uint high, low;
        umulExtended(wet, pc.dryFraction32, high, low);
        // Capped at the limit, so stain (below 2^31) + dried stays below 2^32.
        const uint dried = min(wet < SW_BLOOD_DRY_ALL_BELOW ? wet : high + (low >> 31), limit);
#endif
        if (stain < limit && dried > Amount(0)) {
            wet -= dried;
            stain += dried;
            storeAmount(index, wet);
            storeStain(index, stain);
        }
        if (isWet(wet)) atomicOr(tileWet, 1u);
    }
    barrier();
    if (gl_LocalInvocationIndex == 0u) {
        wetTiles[frameList[gl_WorkGroupID.x]] = tileWet;
        dirtyTiles[frameList[gl_WorkGroupID.x]] = 1u;
    }
}
