#version 460
// Pass 1 of a substep: each texel of an active tile computes, from its own (upwind)
// amount, what it sends along x and along y, quantised once and stored. The gather
// pass moves exactly these amounts, so what leaves one texel arrives whole in the other.
#include "blood_common.glsl"

layout(local_size_x = 16, local_size_y = 16) in;

#ifdef BLOOD_STORAGE_FLOAT
// The most a flux may bring into the texel `target`: a quarter of its room (sims_shared.h).
float headroomOf(uint target) {
    precise float room = float(SW_BLOOD_TEXEL_CAPACITY) / SW_BLOOD_FIXED_ONE - loadAmount(target);
    return room > 0.0 ? room * 0.25 : 0.0;
}
#else
uint headroomOf(uint target) {
    const uint amount = loadAmount(target);
    return amount < SW_BLOOD_TEXEL_CAPACITY ? (SW_BLOOD_TEXEL_CAPACITY - amount) >> 2 : 0u;
}
// amount * fraction32 / 2^32 in exact integer arithmetic, rounded to a whole step as
// pc.rounding says: half up, or up when the dropped fraction is above the hashed bits.
uint scaledRounded(uint amount, uint fraction32, uint texel, uint axis) {
    uint high, low;
    umulExtended(amount, fraction32, high, low);
    if (pc.rounding == SW_BLOOD_ROUNDING_HASHED) return high + (low > swBloodRoundingBits(texel, axis, pc.substep) ? 1u : 0u);
    return high + (low >> 31);
}
#endif

void main() {
    const uvec2 texel = listedTexel();
    if (!insideGrid(texel)) return;
    const uint index = texelIndex(texel);
    const Amount amount = loadAmount(index);
    Flux flux = Flux(0);
    if (isMoving(amount)) {
        Outflow out_ = outflowOf(normals[index]);
        // Nothing crosses a wall (the grid's edge, or a side a seam closed); across a seam
        // the flux goes to the texel the edge table names, stored in this texel's own axes.
        uvec2 targetX = texel, targetY = texel;
        uint back;
        if (out_.step.x != 0 && !neighbourAcross(texel, out_.step.x > 0 ? SIDE_POS_X : SIDE_NEG_X, targetX, back)) out_.step.x = 0;
        if (out_.step.y != 0 && !neighbourAcross(texel, out_.step.y > 0 ? SIDE_POS_Y : SIDE_NEG_Y, targetY, back)) out_.step.y = 0;
        // A flux brings a texel at most a quarter of its room, so no amount passes the
        // capacity and a fixed-point amount can never wrap; fp32 follows the same rule so
        // that all storages run one scheme.
        // A side the outflow does not cross has no target: its index is never read.
        Amount headroomX = Amount(0), headroomY = Amount(0);
        if (out_.step.x != 0) headroomX = headroomOf(texelIndex(targetX));
        if (out_.step.y != 0) headroomY = headroomOf(texelIndex(targetY));
#ifdef BLOOD_STORAGE_FLOAT
        const float sendX = out_.step.x != 0 ? min(amount * out_.fraction.x, headroomX) : 0.0;
        float sendY = out_.step.y != 0 ? min(amount * out_.fraction.y, headroomY) : 0.0;
        sendY = min(sendY, amount - sendX); // rounding must not take more than is there
        flux = vec2(float(out_.step.x) * sendX, float(out_.step.y) * sendY);
#else
        const uint fractionX = uint(min(out_.fraction.x * 4294967296.0, 4294967040.0));
        const uint fractionY = uint(min(out_.fraction.y * 4294967296.0, 4294967040.0));
        const uint sendX = out_.step.x != 0 ? min(scaledRounded(amount, fractionX, index, 0u), headroomX) : 0u;
        uint sendY = out_.step.y != 0 ? min(scaledRounded(amount, fractionY, index, 1u), headroomY) : 0u;
        sendY = min(sendY, amount - sendX); // rounding up twice must not take more than is there
        flux = ivec2(out_.step.x * int(sendX), out_.step.y * int(sendY));
#endif
    }
    fluxes[index] = flux;
}
