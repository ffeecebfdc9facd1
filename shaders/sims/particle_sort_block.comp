#version 460
// One block of SW_PARTICLE_SORT_BLOCK pairs in shared memory, SW_PARTICLE_SORT_BLOCK_THREADS
// threads sharing each step's compare-exchanges.
// First pass (k = 0): each pair's key from its particle's view depth (padding past the
// alive count sorts last), then every sequence length up to the block. Later passes merge
// sequences of length k whose steps of distance a block or more are done (particle_sort_step.comp).
#include "sims/particle_sort_common.glsl"

layout(local_size_x = SW_PARTICLE_SORT_BLOCK_THREADS) in;

shared uvec2 block[SW_PARTICLE_SORT_BLOCK];

// Far first: the float's bits made order-preserving as an unsigned integer, then inverted.
uvec2 keyOf(uint i) {
    if (i >= counters.alive[pc.list]) return uvec2(0xFFFFFFFFu);
    const Particle p = particles[aliveLists[pc.list * pc.capacity + i]];
    const float depth = dot(vec3(p.px, p.py, p.pz) - vec3(pc.eyeX, pc.eyeY, pc.eyeZ),
                            vec3(pc.forwardX, pc.forwardY, pc.forwardZ));
    const uint bits = floatBitsToUint(depth);
    const uint ordered = (bits & 0x80000000u) != 0u ? ~bits : bits | 0x80000000u;
    return uvec2(~ordered, i);
}

void compareExchange(uint base, uint t, uint j, uint k) {
    const uint i = firstOfPair(t, j);
    const uvec2 a = block[i];
    const uvec2 b = block[i + j];
    if (sortsBefore(b, a) == ascendingAt(base + i, k)) {
        block[i] = b;
        block[i + j] = a;
    }
}

void main() {
    const uint threads = SW_PARTICLE_SORT_BLOCK_THREADS;
    const uint base = gl_WorkGroupID.x * SW_PARTICLE_SORT_BLOCK;
    const uint t = gl_LocalInvocationID.x;
    const bool first = pc.k == 0u;
    // Fewer alive than a block: only the next power of two above them is sorted (the rest
    // of the block is never read), which is most of the frames a game has.
    const uint alive = counters.alive[pc.list];
    const uint span = first ? min(SW_PARTICLE_SORT_BLOCK, 1u << (findMSB(max(alive, 2u) - 1u) + 1)) : SW_PARTICLE_SORT_BLOCK;
    for (uint e = t; e < span; e += threads)
        block[e] = first ? keyOf(base + e) : uvec2(pairs[base + e].key, pairs[base + e].index);
    barrier();
    const uint kFirst = first ? 2u : pc.k;
    const uint kLast = first ? span : pc.k;
    for (uint k = kFirst; k <= kLast; k <<= 1) {
        for (uint j = first ? k >> 1 : SW_PARTICLE_SORT_BLOCK / 2u; j > 0u; j >>= 1) {
            for (uint pair = t; pair < span / 2u; pair += threads) compareExchange(base, pair, j, k);
            barrier();
        }
    }
    for (uint e = t; e < span; e += threads) pairs[base + e] = ParticleSortPair(block[e].x, block[e].y);
}
