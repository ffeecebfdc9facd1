// What the sort's passes share (renderer/render/particle_sort.hpp): the bindings, the push
// constants and the bitonic compare-exchange. Pairs are compared as (key, index), a total
// order, so the result is one permutation whatever the network's schedule.
#include "sims/particle_shared.h"

layout(push_constant) uniform SortPush { ParticleSortPushConstants pc; };

layout(std430, binding = SW_PARTICLE_SORT_BINDING_PARTICLES) readonly buffer Particles { Particle particles[]; };
layout(std430, binding = SW_PARTICLE_SORT_BINDING_ALIVE) readonly buffer Alive { uint aliveLists[]; };
layout(std430, binding = SW_PARTICLE_SORT_BINDING_COUNTERS) readonly buffer Counters { ParticleCounters counters; };
layout(std430, binding = SW_PARTICLE_SORT_BINDING_PAIRS) buffer Pairs { ParticleSortPair pairs[]; };
layout(std430, binding = SW_PARTICLE_SORT_BINDING_ARGS) buffer Args { uint args[]; };
layout(std430, binding = SW_PARTICLE_SORT_BINDING_STAGES) readonly buffer Stages { ParticleSortStage stages[]; };

bool sortsBefore(uvec2 a, uvec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); }

// Compare-exchange number t of a step of distance j: the pair (i, i + j) with i's bit j clear.
uint firstOfPair(uint t, uint j) { return 2u * j * (t / j) + (t % j); }

// In the bitonic network, element i's sequence of length k ascends when i's bit k is clear.
bool ascendingAt(uint i, uint k) { return (i & k) == 0u; }
