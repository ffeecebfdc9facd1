#version 460
// Pass 2 of a substep: each texel of an active tile keeps what it did not send and adds
// what its four neighbours sent towards it. It writes only its own amount, so the update
// is in place, race-free and without atomics on amounts: reruns are bit-identical.
// Then the tile records whether blood moved in it, for the next tile list,
// and wet blood, for drying, and that the display must follow its new amounts.
#include "blood_common.glsl"

layout(local_size_x = 16, local_size_y = 16) in;

shared uint tileMoving;
shared uint tileWet;

// The flux a neighbour stored this substep. A neighbour in an inactive tile ran no flux
// pass, so its stored value is stale; an inactive tile holds no moving blood, so its
// true flux is zero.
Flux neighbourFlux(uvec2 texel, uint ownTile) {
    const uint tile = tileIndexOf(texel);
    if (tile != ownTile && activeTiles[tile] == 0u) return Flux(0);
    return fluxes[texelIndex(texel)];
}

void main() {
    if (gl_LocalInvocationIndex == 0u) {
        tileMoving = 0u;
        tileWet = 0u;
    }
    barrier();

    const uvec2 texel = listedTexel();
    if (insideGrid(texel)) {
        const uint index = texelIndex(texel);
        const uint ownTile = tileList[gl_WorkGroupID.x];
        const Flux own = fluxes[index];
        Amount inflow = Amount(0);
        // Across each side, in a fixed order (fp32 sums round): what the neighbour there
        // sent across its side facing this texel.
        for (uint side = SIDE_NEG_X; side <= SIDE_POS_Y; ++side) {
            uvec2 from;
            uint back;
            if (!neighbourAcross(texel, side, from, back)) continue;
            const Flux f = neighbourFlux(from, ownTile);
            const FluxComponent sent = back == SIDE_POS_X ? f.x : back == SIDE_NEG_X ? -f.x : back == SIDE_POS_Y ? f.y : -f.y;
            if (sent > 0) inflow += Amount(sent);
        }
        const Amount kept = loadAmount(index) - Amount(abs(own.x)) - Amount(abs(own.y));
        const Amount updated = kept + inflow;
        storeAmount(index, updated);
        // Blood that moved (sent or received) keeps the tile listed. A texel at or above the
        // threshold that sent nothing cannot send next substep either unless a neighbour
        // changes, and a changing neighbour's tile is listed, so this one is dispatched too:
        // pooled blood against a wall lets the field go idle.
        if (own != Flux(0) || inflow != Amount(0)) atomicOr(tileMoving, 1u); // shared-memory integer atomics: order-free
        if (isWet(updated)) atomicOr(tileWet, 1u);
    }

    barrier();
    if (gl_LocalInvocationIndex == 0u) {
        movingTiles[tileList[gl_WorkGroupID.x]] = tileMoving;
        wetTiles[tileList[gl_WorkGroupID.x]] = tileWet;
        dirtyTiles[tileList[gl_WorkGroupID.x]] = 1u;
    }
}
