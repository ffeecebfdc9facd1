// What every blood pass shares: the buffers, the push constants, and the one function
// that turns a texel's normal and the gravity into the fractions it sends along x and y.
// The arithmetic is `precise` (no fused multiply-add), so the CPU model in
// renderer/sims/blood_scheme.hpp reproduces it bit for bit.
// Storage: BLOOD_STORAGE_FP32 stores amounts and fluxes as float; BLOOD_STORAGE_FP16 stores
// amounts (and stains) as half floats and computes in float (fluxes stay float); otherwise
// they are fixed point (uint amounts, 2^24 steps per unit; int fluxes).
#ifdef BLOOD_STORAGE_FP16
#extension GL_EXT_shader_16bit_storage : require
#define BLOOD_STORAGE_FLOAT 1
#endif
#ifdef BLOOD_STORAGE_FP32
#define BLOOD_STORAGE_FLOAT 1
#endif
#include "sims_shared.h"

layout(push_constant) uniform BloodPush { BloodPushConstants pc; };

#ifdef BLOOD_STORAGE_FLOAT
#define Amount float
#define Flux vec2
#define FluxComponent float
#else
#define Amount uint
#define Flux ivec2
#define FluxComponent int
#endif
#ifdef BLOOD_STORAGE_FP16
#define StoredAmount float16_t
#else
#define StoredAmount Amount
#endif

layout(std430, binding = SW_BLOOD_BINDING_AMOUNTS) buffer Amounts { StoredAmount amounts[]; };
layout(std430, binding = SW_BLOOD_BINDING_NORMALS) readonly buffer Normals { vec2 normals[]; };
layout(std430, binding = SW_BLOOD_BINDING_FLUXES) buffer Fluxes { Flux fluxes[]; };
layout(std430, binding = SW_BLOOD_BINDING_MOVING) buffer Moving { uint movingTiles[]; };
layout(std430, binding = SW_BLOOD_BINDING_ACTIVE) buffer Active { uint activeTiles[]; };
layout(std430, binding = SW_BLOOD_BINDING_TILE_LIST) buffer TileList { uint tileList[]; };
layout(std430, binding = SW_BLOOD_BINDING_DISPATCH) buffer Dispatch { uint groupsX; uint groupsY; uint groupsZ; };
layout(std430, binding = SW_BLOOD_BINDING_STAINS) buffer Stains { StoredAmount stains[]; };
layout(std430, binding = SW_BLOOD_BINDING_WET) buffer Wet { uint wetTiles[]; };
layout(std430, binding = SW_BLOOD_BINDING_FRAME_LIST) buffer FrameList { uint frameList[]; };
layout(std430, binding = SW_BLOOD_BINDING_FRAME_DISPATCH) buffer FrameDispatch { uint frameGroupsX; uint frameGroupsY; uint frameGroupsZ; };
layout(std430, binding = SW_BLOOD_BINDING_DISPLAY) writeonly buffer Display { uint display[]; };
layout(std430, binding = SW_BLOOD_BINDING_DIRTY) buffer Dirty { uint dirtyTiles[]; };
#ifdef HAS_SEAMS
layout(std430, binding = SW_BLOOD_BINDING_SEAM_SLOTS) readonly buffer SeamSlots { uint seamSlots[]; };
layout(std430, binding = SW_BLOOD_BINDING_SEAM_SIDES) readonly buffer SeamSides { uvec4 seamSides[]; };
layout(std430, binding = SW_BLOOD_BINDING_TILE_SEAMS) readonly buffer TileSeams { uvec4 tileSeams[]; };
#endif

// Every pass reads and writes amounts through these: the storage may be narrower than the arithmetic.
Amount loadAmount(uint index) { return Amount(amounts[index]); }
void storeAmount(uint index, Amount value) { amounts[index] = StoredAmount(value); }
Amount loadStain(uint index) { return Amount(stains[index]); }
void storeStain(uint index, Amount value) { stains[index] = StoredAmount(value); }

// Exponent all ones: NaN or +-Inf. A bit test, because a compiler may assume that
// floats are finite and fold isnan()/isinf() away.
bool nonFinite(float value) { return (floatBitsToUint(value) & 0x7f800000u) == 0x7f800000u; }

struct Outflow {
    vec2 fraction; // of the texel's amount, sent along x and along y; each in [0, 0.5]
    ivec2 step;    // -1, 0 or +1: towards which neighbour
};

// d = clamp(N.xy + G.xy, -1, 1)^3, as in NVIDIA's gravity-map sample; the fraction is
// |d| times the substep's CFL number (at most 0.5), so |fx| + |fy| <= 1: the one factor
// that keeps a texel from sending more than it holds. A NaN or Inf in the normal map or
// the gravity stops that texel (fraction 0): it keeps its blood and poisons nothing.
Outflow outflowOf(vec2 normalXY) {
    Outflow result;
    result.fraction = vec2(0.0);
    result.step = ivec2(0);
    precise float sx = normalXY.x + pc.gravityX;
    precise float sy = normalXY.y + pc.gravityY;
    if (nonFinite(sx) || nonFinite(sy)) return result;
    precise float dx = clamp(sx, -1.0, 1.0);
    precise float dy = clamp(sy, -1.0, 1.0);
    precise float cx = dx * dx * dx;
    precise float cy = dy * dy * dy;
    precise float fx = abs(cx) * pc.speedTimesDt;
    precise float fy = abs(cy) * pc.speedTimesDt;
    if (nonFinite(fx) || nonFinite(fy)) return result;
    result.fraction = vec2(fx, fy);
    result.step = ivec2(dx > 0.0 ? 1 : (dx < 0.0 ? -1 : 0), dy > 0.0 ? 1 : (dy < 0.0 ? -1 : 0));
    return result;
}

uint texelIndex(uvec2 texel) { return texel.y * pc.width + texel.x; }
uint tileIndexOf(uvec2 texel) { return (texel.y / SW_BLOOD_TILE_SIZE) * pc.tilesX + texel.x / SW_BLOOD_TILE_SIZE; }

// The texel this invocation owns: its workgroup is one entry of the active-tile list.
uvec2 listedTexel() {
    const uint tile = tileList[gl_WorkGroupID.x];
    const uvec2 origin = uvec2(tile % pc.tilesX, tile / pc.tilesX) * SW_BLOOD_TILE_SIZE;
    return origin + gl_LocalInvocationID.xy;
}

// The texel this invocation owns in a once-a-frame pass over the frame list.
uvec2 frameListedTexel() {
    const uint tile = frameList[gl_WorkGroupID.x];
    return uvec2(tile % pc.tilesX, tile / pc.tilesX) * SW_BLOOD_TILE_SIZE + gl_LocalInvocationID.xy;
}

bool insideGrid(uvec2 texel) { return texel.x < pc.width && texel.y < pc.height; }

// A texel's sides, in the order the gather sums its inflows (BloodSide in blood_surface.hpp).
const uint SIDE_NEG_X = 0u, SIDE_POS_X = 1u, SIDE_NEG_Y = 2u, SIDE_POS_Y = 3u;

// What is across `side` of `texel`: true with the neighbour and the side of it facing
// back; false at a wall (the grid's edge, or a side a seam closed). Mirrors
// neighbourAcross() in renderer/sims/seam_table.cpp.
bool neighbourAcross(uvec2 texel, uint side, out uvec2 neighbour, out uint back) {
#ifdef HAS_SEAMS
    const uint slot = seamSlots[texelIndex(texel)];
    if (slot != 0u) {
        const uint across = seamSides[slot - 1u][side];
        if (across == SW_BLOOD_SEAM_WALL) return false;
        if (across != SW_BLOOD_SEAM_GRID) {
            const uint index = (across - 1u) / 4u;
            neighbour = uvec2(index % pc.width, index / pc.width);
            back = (across - 1u) % 4u;
            return true;
        }
    }
#endif
    back = side ^ 1u;
    const ivec2 offsets[4] = ivec2[4](ivec2(-1, 0), ivec2(1, 0), ivec2(0, -1), ivec2(0, 1));
    const ivec2 target = ivec2(texel) + offsets[side];
    neighbour = uvec2(target);
    return target.x >= 0 && target.y >= 0 && target.x < int(pc.width) && target.y < int(pc.height);
}

float inUnits(Amount amount) {
#ifdef BLOOD_STORAGE_FLOAT
    return amount;
#else
    return float(amount) * (1.0 / SW_BLOOD_FIXED_ONE);
#endif
}

// What the renderer samples (blood_stain.frag, blood_gloss.frag): coverage of the wet
// film and of the stain. Written once a frame, for the tiles whose amounts changed.
void writeDisplay(uint index, Amount wet, Amount stain) {
    const float w = inUnits(wet), s = inUnits(stain);
    const float wetCover = 1.0 - exp(-w * (1.0 / SW_BLOOD_DISPLAY_WET_SCALE));
    const float stainCover = 1.0 - exp(-s * (1.0 / SW_BLOOD_DISPLAY_STAIN_SCALE));
    display[index] = packUnorm4x8(vec4(wetCover, stainCover, 0.0, 1.0));
}

bool isWet(Amount amount) { return amount > Amount(0); }

bool isMoving(Amount amount) {
#ifdef BLOOD_STORAGE_FLOAT
    return amount > 0.0 && amount >= pc.thresholdFloat;
#else
    return amount >= max(pc.thresholdFixed, 1u);
#endif
}
