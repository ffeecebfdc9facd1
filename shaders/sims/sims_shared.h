// Included by C++ and GLSL alike, so the blood step's constants and push-constant
// layout cannot drift apart between the host and the shaders.
#ifndef SW_SIMS_SHARED_H
#define SW_SIMS_SHARED_H

#ifdef __cplusplus
#include <cstdint>
namespace sw::sims::gpu {
using uint = uint32_t;
#endif

// One workgroup is one tile: 16x16 texels, 256 invocations.
#define SW_BLOOD_TILE_SIZE 16u

// Fixed-point amounts: 1.0 unit of blood is 2^24 integer steps (one step ~6e-8).
#define SW_BLOOD_FIXED_ONE 16777216.0
// A texel holding 2^31 steps (128 units) or more accepts no inflow, and one flux moves
// at most 2^29 steps: with at most four inflows a texel below 2^31 ends below 2^32,
// so an amount can never wrap around, whatever the field does. Mass stays exact.
#define SW_BLOOD_ACCEPT_LIMIT 2147483648u
#define SW_BLOOD_MAX_FLUX 536870912u

// Descriptor bindings of the one set every blood pass uses.
#define SW_BLOOD_BINDING_AMOUNTS 0   // uint (fixed) or float (fp32) per texel, in place
#define SW_BLOOD_BINDING_NORMALS 1   // vec2 per texel: the normal map's tangent-space x,y
#define SW_BLOOD_BINDING_FLUXES 2    // per texel: signed outflow along x and along y
#define SW_BLOOD_BINDING_MOVING 3    // uint per tile: 1 when some texel is at or above the threshold
#define SW_BLOOD_BINDING_ACTIVE 4    // uint per tile: 1 when the tile or a 4-neighbour is moving
#define SW_BLOOD_BINDING_TILE_LIST 5 // uint per tile: indices of the active tiles
#define SW_BLOOD_BINDING_DISPATCH 6  // VkDispatchIndirectCommand: x counts the active tiles

// std430 push constants shared by every blood pass (scalars only: same layout in C++).
struct BloodPushConstants {
    uint width;
    uint height;
    uint tilesX;
    uint tilesY;
    float gravityX;       // tangent-space gravity, added to the normal map's x,y
    float gravityY;
    float speedTimesDt;   // texels moved per substep at |direction| = 1; at most 0.5 (CFL)
    float thresholdFloat; // the stop threshold in units (fp32 storage)
    uint thresholdFixed;  // the same in fixed-point steps (fixed storage)
    uint pad0;
    uint pad1;
    uint pad2;
};

#ifdef __cplusplus
} // namespace sw::sims::gpu
#endif
#endif
