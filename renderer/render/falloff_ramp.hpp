#pragma once
// The course article's falloff ramp: a 1D texture that the ramp shader (shaders/ramp.frag)
// reads at min(half-Lambert, facing * SW_RAMP_OUTLINE_SHARPNESS) (shared_types.h). Its dark left end is the
// outline (where the surface turns away from the eye), then a shadow band, a mid band
// and the lit band, with short soft steps between them.
#include "context.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace sw::render {

inline constexpr uint32_t kFalloffRampWidth = 256;

struct RampBand {
    float start;     // coordinate where the band begins (the bands are in order)
    float intensity; // linear light the band gives, the sun's colour times this
};

// The one table of the ramp's look.
inline constexpr std::array<RampBand, 4> kRampBands{{
    {0.00f, 0.015f}, // the outline
    {0.16f, 0.22f},  // turned from the sun, or in its shadow (half-Lambert below 0.5)
    {0.52f, 0.62f},
    {0.78f, 1.00f},
}};
inline constexpr float kRampSoftness = 0.015f; // width of the blend between two bands

// Linear intensities, kFalloffRampWidth texels.
std::vector<float> falloffRampIntensities();

// RGBA8 sRGB texels of falloffRampIntensities() (grey), kFalloffRampWidth x 1.
vk::GpuImage createFalloffRamp(vk::Context& context);

} // namespace sw::render
