#pragma once
// A normalization cube map: each texel holds the unit vector pointing at it, encoded
// 0.5 + 0.5 * v. ps1.1 cannot normalize an interpolated vector, but it can use it as a
// cube map coordinate (an unmodified interpolant) and read the normalized vector back.
#include "context.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace sw::render {

// RGBA8 faces in Vulkan order (+X, -X, +Y, -Y, +Z, -Z), `size` x `size` each.
std::array<std::vector<uint8_t>, 6> normalizationCubeFaces(uint32_t size);

// The unit direction a cube-map lookup reads at texel (x, y) of `face` (Vulkan's face conventions).
std::array<float, 3> cubeTexelDirection(uint32_t face, uint32_t x, uint32_t y, uint32_t size);

vk::GpuImage createNormalizationCube(vk::Context& context, uint32_t size);

} // namespace sw::render
