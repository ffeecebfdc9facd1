#pragma once
// The surface a blood field lives on: its size in texels, its normal map's tangent-space
// x,y per texel (the only per-texel float input of the simulation), and its seams: where
// two charts of the atlas meet in the world although they do not in the atlas.
#include "sims/sims_shared.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace sw::sims {

// A texel's four sides, in the order the gather pass sums its inflows.
enum class BloodSide : uint32_t { NegX = 0, PosX = 1, NegY = 2, PosY = 3 };

// Texel `a`'s side `sideA` faces texel `b`'s side `sideB`: blood that leaves `a` across
// that side arrives in `b`, and back, instead of going to the grid neighbour (which then
// sees a wall on its side facing `a` or `b`). See seam_table.hpp.
struct BloodSeamLink {
    uint32_t a;
    BloodSide sideA;
    uint32_t b;
    BloodSide sideB;
};

struct BloodSurface {
    uint32_t width = 0, height = 0;
    std::vector<float> normals; // 2 per texel, row-major: N.x, N.y
    std::vector<BloodSeamLink> seams;

    BloodSurface() = default;
    BloodSurface(uint32_t w, uint32_t h) : width(w), height(h), normals(size_t{2} * w * h, 0.0f) {}
    size_t texels() const { return size_t{width} * height; }
    uint32_t tilesX() const { return (width + SW_BLOOD_TILE_SIZE - 1) / SW_BLOOD_TILE_SIZE; }
    uint32_t tilesY() const { return (height + SW_BLOOD_TILE_SIZE - 1) / SW_BLOOD_TILE_SIZE; }
};

} // namespace sw::sims
