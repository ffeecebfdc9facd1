#version 460
// One step of the network whose compare distance j is a block or more: each thread
// compare-exchanges one pair in the buffer. Dispatched over exactly half the padded count.
#include "sims/particle_sort_common.glsl"

layout(local_size_x = SW_PARTICLE_SORT_STEP_PAIRS) in;

void main() {
    const uint i = firstOfPair(gl_GlobalInvocationID.x, pc.j);
    const ParticleSortPair a = pairs[i];
    const ParticleSortPair b = pairs[i + pc.j];
    if (sortsBefore(uvec2(b.key, b.index), uvec2(a.key, a.index)) == ascendingAt(i, pc.k)) {
        pairs[i] = b;
        pairs[i + pc.j] = a;
    }
}
