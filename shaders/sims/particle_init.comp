#version 460
// Empties the pool: every slot on the dead list, both alive lists and all counts zero.
#include "particle_common.glsl"

layout(local_size_x = SW_PARTICLE_GROUP_SIZE) in;

void main() {
    const uint i = gl_GlobalInvocationID.x;
    if (i == 0u) {
        counters.dead = pc.capacity;
        counters.alive[0] = 0u;
        counters.alive[1] = 0u;
        counters.emitted = 0u;
        counters.deadBase = 0u;
        counters.aliveBase = 0u;
        counters.deposits = 0u;
        counters.emittedTotal = 0u;
        counters.simulateX = 0u; counters.simulateY = 1u; counters.simulateZ = 1u;
        counters.drawVertexCount = 4u; counters.drawInstanceCount = 0u;
        counters.drawFirstVertex = 0u; counters.drawFirstInstance = 0u;
        counters.nextX = 0u; counters.nextY = 1u; counters.nextZ = 1u;
    }
    // Popped from the end: slot 0 is handed out first.
    if (i < pc.capacity) deadList[i] = pc.capacity - 1u - i;
}
