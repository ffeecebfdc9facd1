#version 460
// Rendering's first pass, after the step and the sort: one billboard instance per alive
// particle, in the sort's order (back to front), with its size and premultiplied colour
// read off the emitter's curves at its life fraction. Dispatched indirectly over the alive count.
#include "sims/particle_shared.h"

layout(local_size_x = SW_PARTICLE_GROUP_SIZE) in;

layout(push_constant) uniform ExpandPush { ParticleExpandPushConstants pc; };
layout(std430, binding = SW_PARTICLE_EXPAND_BINDING_PARTICLES) readonly buffer Particles { Particle particles[]; };
layout(std430, binding = SW_PARTICLE_EXPAND_BINDING_ALIVE) readonly buffer Alive { uint aliveLists[]; };
layout(std430, binding = SW_PARTICLE_EXPAND_BINDING_COUNTERS) readonly buffer Counters { ParticleCounters counters; };
layout(std430, binding = SW_PARTICLE_EXPAND_BINDING_EMITTERS) readonly buffer Emitters { ParticleEmitter emitters[]; };
layout(std430, binding = SW_PARTICLE_EXPAND_BINDING_INSTANCES) writeonly buffer Instances { ParticleInstance instances[]; };
layout(std430, binding = SW_PARTICLE_EXPAND_BINDING_ORDER) readonly buffer Order { ParticleSortPair order[]; };

void main() {
    const uint i = gl_GlobalInvocationID.x;
    if (i >= counters.alive[pc.list]) return;
    const uint slot = order[i].index;
    const Particle p = particles[aliveLists[pc.list * pc.capacity + slot]];
    const ParticleEmitter em = emitters[p.emitter];
    const float segment = clamp(p.age / p.lifetime, 0.0, 1.0) * float(SW_PARTICLE_CURVE_KEYS - 1u);
    const uint k = min(uint(segment), SW_PARTICLE_CURVE_KEYS - 2u);
    const float f = segment - float(k);
    const float size = mix(em.size[k], em.size[k + 1u], f);
    vec4 colour = mix(vec4(em.colour[4u * k], em.colour[4u * k + 1u], em.colour[4u * k + 2u], em.colour[4u * k + 3u]),
                      vec4(em.colour[4u * k + 4u], em.colour[4u * k + 5u], em.colour[4u * k + 6u], em.colour[4u * k + 7u]), f);
    colour.rgb *= colour.a;
    if ((em.flags & SW_PARTICLE_ADDITIVE) != 0u) colour.a = 0.0;
    ParticleInstance instance;
    instance.x = p.px; instance.y = p.py; instance.z = p.pz;
    instance.halfSize = 0.5 * size;
    instance.r = colour.r; instance.g = colour.g; instance.b = colour.b; instance.a = colour.a;
    instances[i] = instance;
}
