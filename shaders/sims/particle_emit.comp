#version 460
// Emission i (of this step's counters.emitted) takes dead slot deadBase + i and becomes
// alive entry aliveBase + i. Its emitter is the one whose request range holds i; the
// random draws come from the emitter's seed and the running emission number.
#include "particle_common.glsl"

layout(local_size_x = SW_PARTICLE_GROUP_SIZE) in;

const float kTwoPi = 6.28318530718;

uint emitterOf(uint request) {
    for (uint e = 0u; e < pc.emitterCount; ++e)
        if (request < emitters[e].firstRequest + emitters[e].requested) return e;
    return pc.emitterCount - 1u;
}

// A direction uniform on the spherical cap of half angle acos(coneCos) around `axis`.
vec3 coneDirection(vec3 axis, float coneCos, float r1, float r2) {
    const float cosTheta = mix(1.0, coneCos, r1);
    const float sinTheta = sqrt(max(0.0, 1.0 - cosTheta * cosTheta));
    const float phi = kTwoPi * r2;
    const vec3 helper = abs(axis.y) < 0.99 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
    const vec3 t = normalize(cross(helper, axis));
    const vec3 b = cross(axis, t);
    return axis * cosTheta + (t * cos(phi) + b * sin(phi)) * sinTheta;
}

void main() {
    const uint i = gl_GlobalInvocationID.x;
    if (i >= counters.emitted) return;
    const uint e = emitterOf(i);
    const ParticleEmitter em = emitters[e];
    const uint slot = deadList[counters.deadBase + i];
    const uint emitId = counters.emittedTotal - counters.emitted + i;

    const vec3 axis = normalize(vec3(em.dirX, em.dirY, em.dirZ));
    const vec3 direction = coneDirection(axis, em.coneCos, random01(em.seed, emitId, 0u), random01(em.seed, emitId, 1u));
    const float speed = mix(em.speedMin, em.speedMax, random01(em.seed, emitId, 2u));
    Particle p;
    p.px = em.originX; p.py = em.originY; p.pz = em.originZ;
    p.age = 0.0;
    p.vx = direction.x * speed; p.vy = direction.y * speed; p.vz = direction.z * speed;
    p.lifetime = mix(em.lifetimeMin, em.lifetimeMax, random01(em.seed, emitId, 3u));
    p.emitter = e;
    p.emitId = emitId;
    p.pad0 = 0u; p.pad1 = 0u;
    particles[slot] = p;
    aliveLists[aliveIndex(currentList(), counters.aliveBase + i)] = slot;
}
