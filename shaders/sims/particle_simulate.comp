#version 460
// One thread per entry of this step's alive list (dispatched indirectly from the count
// the begin pass wrote). Ages the particle, moves it by the exact step, bounces it off
// the level's boxes, and either appends it to the next alive list or returns its slot
// to the dead list. Blood spray that hits a blood surface becomes a deposit instead.
#extension GL_KHR_shader_subgroup_ballot : require
#include "particle_common.glsl"

layout(local_size_x = SW_PARTICLE_GROUP_SIZE) in;

// Pushed this far outside the face it hit, so the next step starts outside the box.
const float kSkin = 1e-4;

struct Hit {
    bool hit;
    uint box;
};

// Resolves the first box the end point lies in: the face crossed is the one on the axis
// whose slab the segment entered last (or, already inside at the start, the nearest face).
Hit collide(vec3 start, inout vec3 x, inout vec3 v, float restitution) {
    Hit result;
    result.hit = false;
    result.box = 0u;
    for (uint b = 0u; b < pc.boxCount; ++b) {
        const vec3 lo = vec3(boxes[b].minX, boxes[b].minY, boxes[b].minZ);
        const vec3 hi = vec3(boxes[b].maxX, boxes[b].maxY, boxes[b].maxZ);
        if (any(lessThan(x, lo)) || any(greaterThan(x, hi))) continue;
        int axis = -1;
        float face = 0.0, outward = 0.0, latest = -1.0;
        for (int k = 0; k < 3; ++k) {
            const float moved = x[k] - start[k];
            if (start[k] < lo[k] && moved > 0.0) {
                const float t = (lo[k] - start[k]) / moved;
                if (t > latest) { latest = t; axis = k; face = lo[k]; outward = -1.0; }
            } else if (start[k] > hi[k] && moved < 0.0) {
                const float t = (hi[k] - start[k]) / moved;
                if (t > latest) { latest = t; axis = k; face = hi[k]; outward = 1.0; }
            }
        }
        if (axis < 0) {
            float nearest = 3.4e38;
            for (int k = 0; k < 3; ++k) {
                if (x[k] - lo[k] < nearest) { nearest = x[k] - lo[k]; axis = k; face = lo[k]; outward = -1.0; }
                if (hi[k] - x[k] < nearest) { nearest = hi[k] - x[k]; axis = k; face = hi[k]; outward = 1.0; }
            }
        }
        x[axis] = face + outward * kSkin;
        if (v[axis] * outward < 0.0) v[axis] = -v[axis] * restitution;
        result.hit = true;
        result.box = b;
    }
    return result;
}

void retire(uint slot) { deadList[atomicAdd(counters.dead, 1u)] = slot; }

// One atomic per subgroup instead of one per survivor: on every invocation that keeps
// its particle, the subgroup's lowest such lane reserves room for all of them. A single
// contended counter otherwise serialises the pass.
void keepAlive(uint slot) {
    const uvec4 keeping = subgroupBallot(true);
    const uint count = subgroupBallotBitCount(keeping);
    uint base = 0u;
    if (subgroupElect()) base = atomicAdd(counters.alive[nextList()], count);
    base = subgroupBroadcastFirst(base);
    aliveLists[aliveIndex(nextList(), base + subgroupBallotExclusiveBitCount(keeping))] = slot;
}

void main() {
    const uint i = gl_GlobalInvocationID.x;
    if (i >= counters.alive[currentList()]) return;
    const uint slot = aliveLists[aliveIndex(currentList(), i)];
    Particle p = particles[slot];
    p.age += pc.dt;
    if (p.age >= p.lifetime) {
        retire(slot);
        return;
    }
    const ParticleEmitter em = emitters[p.emitter];
    const vec3 start = vec3(p.px, p.py, p.pz);
    vec3 x = start;
    vec3 v = vec3(p.vx, p.vy, p.vz);
    exactStep(x, v, vec3(em.accelX, em.accelY, em.accelZ), em.drag, pc.dt);

    if ((em.flags & SW_PARTICLE_COLLIDE) != 0u) {
        const Hit hit = collide(start, x, v, em.restitution);
        if (hit.hit && (em.flags & SW_PARTICLE_DEPOSIT) != 0u && boxes[hit.box].surface >= 0) {
            const ParticleBox box = boxes[hit.box];
            const uint d = atomicAdd(counters.deposits, 1u);
            if (d < pc.depositCapacity) {
                BloodDeposit deposit;
                deposit.u = dot(x, vec3(box.uAxisX, box.uAxisY, box.uAxisZ)) + box.uOffset;
                deposit.v = dot(x, vec3(box.vAxisX, box.vAxisY, box.vAxisZ)) + box.vOffset;
                deposit.amount = em.depositAmount;
                deposit.surface = box.surface;
                deposits[d] = deposit;
            }
            retire(slot);
            return;
        }
    }
    p.px = x.x; p.py = x.y; p.pz = x.z;
    p.vx = v.x; p.vy = v.y; p.vz = v.z;
    particles[slot] = p;
    keepAlive(slot);
}
