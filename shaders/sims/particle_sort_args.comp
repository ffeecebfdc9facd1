#version 460
// The sort's first pass, one workgroup: each dispatch of the network gets its workgroup
// count from this frame's alive count. The pairs pad to P, the next power of two (at least
// a block); dispatches for sequences longer than P get zero workgroups, so a frame with
// few particles runs only the first block's pass and one with none runs nothing.
#include "sims/particle_sort_common.glsl"

layout(local_size_x = 64) in;

void main() {
    const uint alive = counters.alive[pc.list];
    // One alive still runs the block pass: the expand reads the order it writes.
    const uint padded = alive == 0u ? 0u : max(SW_PARTICLE_SORT_BLOCK, 1u << (findMSB(max(alive, 2u) - 1u) + 1));
    for (uint s = gl_LocalInvocationID.x; s < pc.stageCount; s += gl_WorkGroupSize.x) {
        const ParticleSortStage stage = stages[s];
        args[3u * s] = stage.k <= padded ? padded / stage.elementsPerGroup : 0u;
        args[3u * s + 1u] = 1u;
        args[3u * s + 2u] = 1u;
    }
}
