#pragma once
// The surface a blood field lives on: its size in texels and its normal map's
// tangent-space x,y per texel (the only per-texel float input of the simulation).
#include "sims/sims_shared.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace sw::sims {

struct BloodSurface {
    uint32_t width = 0, height = 0;
    std::vector<float> normals; // 2 per texel, row-major: N.x, N.y

    BloodSurface() = default;
    BloodSurface(uint32_t w, uint32_t h) : width(w), height(h), normals(size_t{2} * w * h, 0.0f) {}
    size_t texels() const { return size_t{width} * height; }
    uint32_t tilesX() const { return (width + SW_BLOOD_TILE_SIZE - 1) / SW_BLOOD_TILE_SIZE; }
    uint32_t tilesY() const { return (height + SW_BLOOD_TILE_SIZE - 1) / SW_BLOOD_TILE_SIZE; }
};

} // namespace sw::sims
