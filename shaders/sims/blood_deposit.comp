#version 460
// Landed blood spray enters the field on the GPU, with no host round trip: one thread per
// deposit of the list the particle pool wrote (copied into this field's deposit buffer).
// Fixed storage only. Each deposit is quantised once, as the host's toFixed() does, and
// added with a saturating compare-and-swap: min(amount + steps, limit) in any order gives
// the same texel, so the field stays bit-identical between runs whatever the atomics' order.
// With DEPOSIT_FLAGS, a second dispatch after a barrier sets the flags of the tiles that
// took a deposit (moving, wet, dirty) from the texels' final amounts.
#include "blood_common.glsl"
#include "particle_shared.h"

layout(local_size_x = 64) in;

layout(std430, binding = SW_BLOOD_BINDING_DEPOSITS) readonly buffer Deposits {
    BloodDepositHeader header;
    BloodDeposit deposits[];
};

const uint HIGHEST = SW_BLOOD_TEXEL_CAPACITY - 1u;

// toFixed(): round half up; a float at or above 2^23 steps is already whole.
uint quantised(float units) {
    if (!(units > 0.0)) return 0u; // NaN and negatives too
    precise float steps = units * SW_BLOOD_FIXED_ONE;
    if (steps >= float(HIGHEST)) return HIGHEST;
    return steps >= 8388608.0 ? uint(steps) : uint(floor(steps + 0.5));
}

void main() {
    const uint i = gl_GlobalInvocationID.x;
    if (i >= min(header.count, pc.depositCapacity)) return;
    const BloodDeposit deposit = deposits[i];
    if (deposit.surface != pc.surface) return;
    if (!(deposit.u >= 0.0 && deposit.u < 1.0 && deposit.v >= 0.0 && deposit.v < 1.0)) return; // NaN too
    precise float fx = deposit.u * float(pc.width);
    precise float fy = deposit.v * float(pc.height);
    const uvec2 texel = uvec2(min(uint(fx), pc.width - 1u), min(uint(fy), pc.height - 1u));
    const uint index = texelIndex(texel);
#ifdef DEPOSIT_FLAGS
    const uint amount = loadAmount(index);
    const uint tile = tileIndexOf(texel);
    if (isMoving(amount)) atomicOr(movingTiles[tile], 1u);
    if (isWet(amount)) atomicOr(wetTiles[tile], 1u);
    atomicOr(dirtyTiles[tile], 1u);
#else
    const uint steps = quantised(deposit.amount);
    uint current = amounts[index];
    for (;;) {
        const uint add = min(steps, current < HIGHEST ? HIGHEST - current : 0u);
        if (add == 0u) break;
        const uint seen = atomicCompSwap(amounts[index], current, current + add);
        if (seen == current) break;
        current = seen;
    }
#endif
}
