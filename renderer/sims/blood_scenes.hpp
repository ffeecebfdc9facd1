#pragma once
// Fields for the tests and the benchmark: a surface with a noisy normal map, a blob of blood.
#include "blood_surface.hpp"

#include <cmath>
#include <cstdint>
#include <vector>

namespace sw::sims::scenes {

// Normal-map x,y in [-amplitude, amplitude], from a fixed-seed generator: noise
// strong enough that |dx| + |dy| exceeds 1 in places, the NVIDIA sample's failure case.
inline BloodSurface noisySurface(uint32_t width, uint32_t height, float amplitude, uint32_t seed = 1) {
    BloodSurface surface(width, height);
    uint32_t state = seed * 2654435761u + 1u;
    for (float& n : surface.normals) {
        state = state * 1664525u + 1013904223u; // LCG: the same field on every machine
        n = amplitude * (static_cast<float>(state >> 8) / 8388608.0f - 1.0f);
    }
    return surface;
}

// `units` of blood in each texel of a centred square covering about `fraction` of the field.
inline std::vector<double> blob(const BloodSurface& surface, double fraction, double units) {
    std::vector<double> amounts(surface.texels(), 0.0);
    const double side = std::sqrt(fraction);
    const auto w = static_cast<uint32_t>(surface.width * side + 0.5), h = static_cast<uint32_t>(surface.height * side + 0.5);
    const uint32_t x0 = (surface.width - w) / 2, y0 = (surface.height - h) / 2;
    for (uint32_t y = y0; y < y0 + h; ++y)
        for (uint32_t x = x0; x < x0 + w; ++x) amounts[size_t{y} * surface.width + x] = units;
    return amounts;
}

} // namespace sw::sims::scenes
