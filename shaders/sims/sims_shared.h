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
// A texel holds at most 2^31 steps (128 units). A flux into a texel moves at most a
// quarter of the room it has left, floor((capacity - amount) / 4): with at most four
// inflows a texel never passes the capacity, so an amount can never wrap around. The cap
// is continuous in the target's amount (no amount at which a whole flux is refused):
// two fields a rounding apart stay a rounding apart near a full texel.
#define SW_BLOOD_TEXEL_CAPACITY 2147483648u

// How a flux is rounded to a whole step (BloodPushConstants::rounding). Nearest rounds
// half up; hashed rounds up with a probability equal to the fraction dropped, the random
// bits a hash of (texel, axis, substep): unbiased, and uncorrelated between neighbours
// and substeps, so rounding errors cancel instead of adding up over a long run, while
// the field stays bit-identical between runs and between the GPU and the CPU model.
#define SW_BLOOD_ROUNDING_NEAREST 0u
#define SW_BLOOD_ROUNDING_HASHED 1u

// Descriptor bindings of the one set every blood pass uses.
#define SW_BLOOD_BINDING_AMOUNTS 0   // uint (fixed) or float (fp32) per texel, in place
#define SW_BLOOD_BINDING_NORMALS 1   // vec2 per texel: the normal map's tangent-space x,y
#define SW_BLOOD_BINDING_FLUXES 2    // per texel: signed outflow along x and along y
#define SW_BLOOD_BINDING_MOVING 3    // uint per tile: 1 when some texel is at or above the threshold
#define SW_BLOOD_BINDING_ACTIVE 4    // uint per tile: 1 when the tile or a 4-neighbour is moving
#define SW_BLOOD_BINDING_TILE_LIST 5 // uint per tile: indices of the active tiles
#define SW_BLOOD_BINDING_DISPATCH 6  // VkDispatchIndirectCommand: x counts the active tiles
#define SW_BLOOD_BINDING_STAINS 7    // uint (fixed) or float (fp32) per texel: dried blood, never moves
#define SW_BLOOD_BINDING_WET 8       // uint per tile: 1 when some texel holds wet blood (drying visits it)
#define SW_BLOOD_BINDING_FRAME_LIST 9  // uint per tile: the once-a-frame passes' tiles (wet ones to dry, dirty ones to display)
#define SW_BLOOD_BINDING_FRAME_DISPATCH 10 // VkDispatchIndirectCommand: x counts the frame list
#define SW_BLOOD_BINDING_DISPLAY 11  // uint per texel: RGBA8 for the renderer (r wet film, g stain)
#define SW_BLOOD_BINDING_DEPOSITS 12 // BloodDepositHeader + BloodDeposit list: landed spray, copied from the particle pool
#define SW_BLOOD_BINDING_DIRTY 13    // uint per tile: 1 when its amounts changed since the display was last written
// The edge table (renderer/sims/seam_table.hpp), read by shaders built with HAS_SEAMS:
#define SW_BLOOD_BINDING_SEAM_SLOTS 14 // uint per texel: 0, or 1 + its slot
#define SW_BLOOD_BINDING_SEAM_SIDES 15 // uvec4 per slot: what is across each side
#define SW_BLOOD_BINDING_TILE_SEAMS 16 // uvec4 per tile: 0, or 1 + a tile a seam joins it to
// A slot's side: the grid neighbour as usual, a wall, or 1 + 4 * texel + side across a seam.
#define SW_BLOOD_SEAM_GRID 0u
#define SW_BLOOD_SEAM_WALL 0xffffffffu

// Drying: a texel holding less than this (1/1024 unit) dries out whole, so drying ends
// and a dried-out tile stops being visited; above it a texel dries by the frame's fraction.
#define SW_BLOOD_DRY_ALL_BELOW 16384u
// A texel whose stain reaches 2^31 steps stops drying (its blood stays wet), so the stain
// can never wrap either: wet + stain stays exact.
#define SW_BLOOD_STAIN_LIMIT 2147483648u
// The display: coverage = 1 - exp(-amount / scale), scale in units: a film a few scales
// thick (the trail a run leaves at the stop threshold) hides the surface's colour.
#define SW_BLOOD_DISPLAY_WET_SCALE 0.01
#define SW_BLOOD_DISPLAY_STAIN_SCALE 0.006
// Deposits one frame's spray may add (the particle pool's deposit capacity at most).
#define SW_BLOOD_MAX_DEPOSITS 4096u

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
    uint dryFraction32;   // drying pass: the part of a texel's wet blood that dries this frame, 0.32 fixed point
    int surface;          // deposit pass: the surface index this field takes deposits for
    uint depositCapacity; // deposit pass: entries in the deposit list
    uint rounding;        // flux pass (fixed storage): SW_BLOOD_ROUNDING_*
    uint substep;         // flux pass: the field's substep count, an input of the hashed rounding
};

#ifdef __cplusplus
#define SW_SHARED_FUNCTION inline
#else
#define SW_SHARED_FUNCTION
#endif

// An integer hash with full avalanche (the "lowbias32" constants of C. Wellons' hash
// prospector); the same bits in C++ and GLSL, where uint arithmetic wraps alike.
SW_SHARED_FUNCTION uint swBloodMix(uint x) {
    x ^= x >> 16u;
    x *= 0x7feb352du;
    x ^= x >> 15u;
    x *= 0x846ca68bu;
    x ^= x >> 16u;
    return x;
}

// The hashed rounding's threshold for the flux of `texel` along `axis` (0: x, 1: y) in
// substep `substep`: the flux rounds up when the fraction dropped, in 0.32 fixed point,
// is above it.
SW_SHARED_FUNCTION uint swBloodRoundingBits(uint texel, uint axis, uint substep) {
    return swBloodMix(texel ^ swBloodMix(substep * 2u + axis));
}

// The deposit pass's input: a count (as the particle pool counted it, possibly above the
// capacity), then the deposits.
struct BloodDepositHeader {
    uint count;
    uint pad0, pad1, pad2;
};

#ifdef __cplusplus
} // namespace sw::sims::gpu
#endif
#endif
