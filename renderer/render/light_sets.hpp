#pragma once
// Per-draw light lists without integer indexing in the pixel shader: a frame has at most
// SW_MAX_POINT_LIGHTS point lights, so every subset of them fits in a table of
// 2^SW_MAX_POINT_LIGHTS light blocks. Each draw binds the block of the lights that reach
// its bounds (a dynamic uniform offset), and the shaders' loops and unrolled slots see
// only those: ps3.0 stops its loop after the last, ps2.0's single slot gets the nearest
// light that matters, ps1.1's vertex lighting skips the rest.
#include "scene.hpp"
#include "shared_types.h"

#include <array>
#include <cstdint>

namespace sw::render {

inline constexpr uint32_t kLightSubsetCount = 1u << SW_MAX_POINT_LIGHTS;

// How far a light reaches: where its window reaches zero, or for an unlimited light where
// it falls below 1/256 of full white (light_volume.hpp's radius, held in passParams.w).
float lightReach(const gpu::PointLight& light);

// Bit i set: point light i of `frame` reaches some point of `box`.
uint32_t lightMaskFor(const gpu::LightUniforms& frame, const scene::Bounds& box);

// Bit i set: point light i of `frame` is a spot (its cone passes less than everything).
uint32_t spotLightsMask(const gpu::LightUniforms& frame);

// The mask of every light the frame holds: the block identical to `frame`.
uint32_t allLightsMask(const gpu::LightUniforms& frame);

// Block `mask` holds the lights of `frame` whose bit is set, in the frame's order
// (nearest the camera's focus first), the unused slots zero. Its per-pixel count (y)
// counts those among the frame's first lightCount.y (ps1.1's lights lit in passes of
// their own), so the vertex lighting of ps1.1 skips exactly those.
std::array<gpu::LightUniforms, kLightSubsetCount> lightSubsets(const gpu::LightUniforms& frame);

} // namespace sw::render
