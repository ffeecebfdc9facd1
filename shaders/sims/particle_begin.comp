#version 460
// One thread, alone in its dispatch: every count it reads was finished by the previous
// dispatch and the barrier after it. Emission takes min(requested, dead) slots from the
// top of the dead list, so the emit pass needs no atomics and is deterministic.
#include "particle_common.glsl"

layout(local_size_x = 1) in;

void main() {
    const uint emitted = min(pc.requested, counters.dead);
    const uint current = currentList();
    counters.emitted = emitted;
    counters.deadBase = counters.dead - emitted;
    counters.dead -= emitted;
    counters.aliveBase = counters.alive[current];
    counters.alive[current] += emitted;
    counters.emittedTotal += emitted;
    counters.alive[nextList()] = 0u;
    counters.simulateX = (counters.alive[current] + SW_PARTICLE_GROUP_SIZE - 1u) / SW_PARTICLE_GROUP_SIZE;
    counters.simulateY = 1u;
    counters.simulateZ = 1u;
}
