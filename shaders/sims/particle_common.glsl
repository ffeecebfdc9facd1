// What every particle compute pass shares: the buffers, the push constants, the hash
// that makes emission deterministic, and the exact step under constant acceleration
// with linear drag. Layouts live in particle_shared.h, shared with the host.
#include "sims/particle_shared.h"

layout(push_constant) uniform ParticlePush { ParticlePushConstants pc; };

layout(std430, binding = SW_PARTICLE_BINDING_PARTICLES) buffer Particles { Particle particles[]; };
layout(std430, binding = SW_PARTICLE_BINDING_DEAD) buffer Dead { uint deadList[]; };
layout(std430, binding = SW_PARTICLE_BINDING_ALIVE) buffer Alive { uint aliveLists[]; };
layout(std430, binding = SW_PARTICLE_BINDING_COUNTERS) buffer Counters { ParticleCounters counters; };
layout(std430, binding = SW_PARTICLE_BINDING_EMITTERS) readonly buffer Emitters { ParticleEmitter emitters[]; };
layout(std430, binding = SW_PARTICLE_BINDING_BOXES) readonly buffer Boxes { ParticleBox boxes[]; };
layout(std430, binding = SW_PARTICLE_BINDING_DEPOSITS) buffer Deposits { BloodDeposit deposits[]; };

uint currentList() { return pc.current; }
uint nextList() { return 1u - pc.current; }
uint aliveIndex(uint list, uint i) { return list * pc.capacity + i; }

// PCG hash (Jarzynski & Olano 2020): a particle's random numbers depend only on the
// emitter's seed and the particle's emission number, never on the order threads ran.
uint pcgHash(uint v) {
    uint state = v * 747796405u + 2891336453u;
    uint word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
    return (word >> 22u) ^ word;
}
float random01(uint seed, uint emitId, uint draw) {
    return float(pcgHash(seed ^ pcgHash(emitId * 8u + draw)) >> 8u) * (1.0 / 16777216.0);
}

// The exact solution of x'' = a - c x' over dt:
//   v(dt) = v0 e^{-c dt} + a (1 - e^{-c dt}) / c
//   x(dt) = x0 + v0 (1 - e^{-c dt}) / c + a (dt - (1 - e^{-c dt}) / c) / c
// With c = 0 this is x += v dt + a dt^2 / 2, v += a dt: exact for any dt, so the path
// does not depend on the frame rate. For small c dt the two factors cancel badly in
// float, so they come from their series (truncation below 5e-8 relative at k = 0.25).
const float kSeriesBelow = 0.25;
void exactStep(inout vec3 x, inout vec3 v, vec3 a, float c, float dt) {
    const float k = c * dt;
    const float decay = exp(-k);
    float f1, f2; // (1 - e^{-k}) / c and (dt - f1) / c
    if (k < kSeriesBelow) {
        f1 = dt * (1.0 + k * (-1.0 / 2.0 + k * (1.0 / 6.0 + k * (-1.0 / 24.0 + k * (1.0 / 120.0 - k / 720.0)))));
        f2 = dt * dt * (1.0 / 2.0 + k * (-1.0 / 6.0 + k * (1.0 / 24.0 + k * (-1.0 / 120.0 + k * (1.0 / 720.0 - k / 5040.0)))));
    } else {
        f1 = (1.0 - decay) / c;
        f2 = (dt - f1) / c;
    }
    x += v * f1 + a * f2;
    v = v * decay + a * f1;
}
