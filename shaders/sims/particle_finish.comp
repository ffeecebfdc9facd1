#version 460
// One thread, in its own dispatch after the simulate pass and a barrier: only then has
// every workgroup of the simulate pass added its survivors to the next alive count (a
// barrier inside one workgroup would not order the others). Writes the draw's and the
// rendering passes' indirect arguments from that count.
#include "particle_common.glsl"

layout(local_size_x = 1) in;

void main() {
    const uint alive = counters.alive[nextList()];
    counters.drawVertexCount = 4u; // a triangle strip per billboard
    counters.drawInstanceCount = alive;
    counters.drawFirstVertex = 0u;
    counters.drawFirstInstance = 0u;
    counters.nextX = (alive + SW_PARTICLE_GROUP_SIZE - 1u) / SW_PARTICLE_GROUP_SIZE;
    counters.nextY = 1u;
    counters.nextZ = 1u;
}
