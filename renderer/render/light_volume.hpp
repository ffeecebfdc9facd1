#pragma once
// ps1.1 reads a point light's falloff from a 3D texture (its multipass lighting's light
// pass, and its one-pass lit shader): the vertex shader maps the offset from the light,
// divided by the light's radius, to [0, 1]^3, and one volume lookup (an unmodified
// interpolant, as ps1.1 requires) returns the same windowed inverse-square falloff the
// ps3.0 shader computes.
#include "context.hpp"
#include "shared_types.h"

#include <cstdint>
#include <vector>

namespace sw::render {

// Distances below this fraction of the radius are lit as if at it: 1/d^2 stays finite
// and the texture stays in [0, 1]; the pass's colour is scaled by 1 / kNearFraction^2.
inline constexpr float kLightVolumeNearFraction = SW_LIGHT_VOLUME_NEAR_FRACTION;
inline constexpr uint32_t kLightVolumeSize = 32;

// Two channels per texel, for u = |offset| / radius and window = clamp(1 - u^4):
//   r: f(u) = window(u) * near^2 / max(u, near)^2, the falloff the light pass multiplies
//      by N.L from a normalization cube;
//   g: f(u) * near / max(u, near), for ps1.1's one-pass lit shader, whose vertices pass
//      N.(offset / radius) = N.L * u instead: linear in the position, so it interpolates
//      exactly across a large triangle, and g's 1/u gives back N.L * f (its colour scaled
//      by 1 / near more).
// 16-bit texels, x fastest, then y, then z.
std::vector<uint16_t> lightVolumeTexels(uint32_t size);

// The radius past which a light adds nothing: its range, or where an unlimited light
// falls below 1/256 of full white (intensity in candela).
float lightPassRadius(float range, float intensityCandela);

vk::GpuImage createLightVolume(vk::Context& context);

} // namespace sw::render
