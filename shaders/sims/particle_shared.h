// Included by C++ and GLSL alike, so the particle pool's layouts and constants cannot
// drift apart between the host and the shaders. Structs hold scalars only, so std430
// and C++ lay them out the same way.
#ifndef SW_PARTICLE_SHARED_H
#define SW_PARTICLE_SHARED_H

#ifdef __cplusplus
#include <cstdint>
namespace sw::sims::gpu {
using uint = uint32_t;
#endif

#define SW_PARTICLE_GROUP_SIZE 64u
// Emitters whose table fits one vkCmdUpdateBuffer (at most 65536 bytes).
#define SW_PARTICLE_MAX_EMITTERS 256u
// Keys of the size and colour curves, at life fractions 0, 1/3, 2/3 and 1.
#define SW_PARTICLE_CURVE_KEYS 4u

// Emitter flags.
#define SW_PARTICLE_COLLIDE 1u  // collide with the level's boxes
#define SW_PARTICLE_DEPOSIT 2u  // on hitting a box with a blood surface: deposit and die
#define SW_PARTICLE_ADDITIVE 4u // drawn adding light (alpha 0 in premultiplied blending)

// Descriptor bindings of the one set every particle compute pass uses.
#define SW_PARTICLE_BINDING_PARTICLES 0 // Particle per slot
#define SW_PARTICLE_BINDING_DEAD 1      // uint per slot: free slots, dead count in the counters
#define SW_PARTICLE_BINDING_ALIVE 2     // uint per slot, twice: this step's and the next step's alive list
#define SW_PARTICLE_BINDING_COUNTERS 3  // ParticleCounters, also the indirect arguments
#define SW_PARTICLE_BINDING_EMITTERS 4  // ParticleEmitter per emitter
#define SW_PARTICLE_BINDING_BOXES 5     // ParticleBox per box of the level
#define SW_PARTICLE_BINDING_DEPOSITS 6  // BloodDeposit per deposit

// The expand pass (rendering): the alive particles as billboard instances.
#define SW_PARTICLE_EXPAND_BINDING_PARTICLES 0
#define SW_PARTICLE_EXPAND_BINDING_ALIVE 1
#define SW_PARTICLE_EXPAND_BINDING_COUNTERS 2
#define SW_PARTICLE_EXPAND_BINDING_EMITTERS 3
#define SW_PARTICLE_EXPAND_BINDING_INSTANCES 4
#define SW_PARTICLE_EXPAND_BINDING_ORDER 5 // the sort's ParticleSortPair per instance

// The back-to-front sort of ps3.0's alpha-blended billboards (renderer/render/particle_sort.*):
// a bitonic network over (key, alive index) pairs. Blocks of SW_PARTICLE_SORT_BLOCK pairs
// sort and merge in shared memory; only the steps between blocks go through the buffer.
#define SW_PARTICLE_SORT_BLOCK 1024u
// A block pass's threads, each taking every 64th compare-exchange of a step: one wave on
// most GPUs (lavapipe's cost per step did not change between 8 and 512).
#define SW_PARTICLE_SORT_BLOCK_THREADS 64u
#define SW_PARTICLE_SORT_STEP_PAIRS 64u // compare-exchanges per workgroup of a step between blocks
#define SW_PARTICLE_SORT_BINDING_PARTICLES 0
#define SW_PARTICLE_SORT_BINDING_ALIVE 1
#define SW_PARTICLE_SORT_BINDING_COUNTERS 2
#define SW_PARTICLE_SORT_BINDING_PAIRS 3  // ParticleSortPair per element, padded to a power of two
#define SW_PARTICLE_SORT_BINDING_ARGS 4   // VkDispatchIndirectCommand per dispatch of the network
#define SW_PARTICLE_SORT_BINDING_STAGES 5 // ParticleSortStage per dispatch of the network

struct Particle {
    float px, py, pz;
    float age;      // seconds since emission
    float vx, vy, vz;
    float lifetime; // seconds; dies when age reaches it
    uint emitter;   // index into the emitter table
    uint emitId;    // the pool's running emission number: names the particle across runs
    uint pad0, pad1;
};

struct ParticleEmitter {
    float originX, originY, originZ;
    float coneCos;     // cos of the half angle around the direction
    float dirX, dirY, dirZ;
    float speedMin;
    float speedMax;
    float lifetimeMin;
    float lifetimeMax;
    float drag;        // c in v' = a - c v: v decays by exp(-c t)
    float accelX, accelY, accelZ;
    float restitution; // normal speed kept after a bounce
    uint firstRequest; // this step's requests of all emitters before this one
    uint requested;    // particles this emitter asks for this step
    uint flags;        // SW_PARTICLE_*
    float depositAmount; // blood units per particle (SW_PARTICLE_DEPOSIT)
    float size[SW_PARTICLE_CURVE_KEYS];
    float colour[4 * SW_PARTICLE_CURVE_KEYS]; // rgba per key
    uint seed;
    uint pad0;
};

// A box of the level. A box with a blood surface maps a world point p to that
// surface's UV as (dot(p, uAxis) + uOffset, dot(p, vAxis) + vOffset).
struct ParticleBox {
    float minX, minY, minZ;
    int surface; // -1: no blood surface
    float maxX, maxY, maxZ;
    float pad0;
    float uAxisX, uAxisY, uAxisZ;
    float uOffset;
    float vAxisX, vAxisY, vAxisZ;
    float vOffset;
};

struct BloodDeposit {
    float u, v;    // surface UV in [0, 1)
    float amount;  // blood units
    int surface;
};

struct ParticleCounters {
    uint dead;
    uint alive[2];
    uint emitted;      // this step's emission: min(requested, dead)
    uint deadBase;     // emission takes dead[deadBase + i]
    uint aliveBase;    // and appends it at alive[current][aliveBase + i]
    uint deposits;     // deposits written (may exceed the buffer: the excess is dropped)
    uint emittedTotal; // the running emission number of the next particle
    uint simulateX, simulateY, simulateZ; // VkDispatchIndirectCommand over this step's alive list
    uint pad0;
    uint drawVertexCount, drawInstanceCount, drawFirstVertex, drawFirstInstance; // VkDrawIndirectCommand
    uint nextX, nextY, nextZ; // VkDispatchIndirectCommand over the next alive list (rendering's passes)
    uint pad1;
};
#define SW_PARTICLE_SIMULATE_ARGS_OFFSET 32u
#define SW_PARTICLE_DRAW_ARGS_OFFSET 48u
#define SW_PARTICLE_NEXT_ARGS_OFFSET 64u

// One billboard: what the vertex shader reads per instance.
struct ParticleInstance {
    float x, y, z;
    float halfSize;
    float r, g, b, a; // premultiplied; a = 0 for additive effects
};

// Ascending (key, index) is back to front: the key is the view depth's order, inverted.
struct ParticleSortPair {
    uint key;
    uint index; // into the alive list
};

// One dispatch of the network, run when it sorts sequences of `k` or fewer and the padded
// count reaches k; `elementsPerGroup` turns the padded count into its workgroup count.
struct ParticleSortStage {
    uint k;
    uint elementsPerGroup;
};

struct ParticleSortPushConstants {
    float eyeX, eyeY, eyeZ;
    uint list; // the alive list the last step wrote
    float forwardX, forwardY, forwardZ; // the view direction, unit length
    uint capacity;
    uint k;    // the bitonic sequence length being merged; 0: the first pass (keys, then every k up to a block)
    uint j;    // the compare distance of a step between blocks
    uint stageCount;
    uint pad0;
};

struct ParticleExpandPushConstants {
    uint list;     // the alive list the last step wrote
    uint capacity;
};

// std430 push constants shared by every particle pass.
struct ParticlePushConstants {
    float dt;
    uint capacity;
    uint current;        // 0 or 1: which alive list this step reads
    uint requested;      // all emitters' requests this step
    uint emitterCount;
    uint boxCount;
    uint depositCapacity;
    uint pad0;
};

#ifdef __cplusplus
} // namespace sw::sims::gpu
#endif
#endif
