#pragma once
// Samplers made, checked and named in one place.
#include "device.hpp"

namespace sw::vk {

Sampler createSampler(const Device& device, const VkSamplerCreateInfo& info, const char* name);
// One mip level, clamped to the edge on every axis: the samplers of render targets,
// font atlases and simulation displays.
Sampler createClampedSampler(const Device& device, VkFilter filter, const char* name);
// A shadow map's depth compare (LESS_OR_EQUAL), outside the map lit (an opaque white
// border); filtered linearly where `depthFormat` allows it (lavapipe 22.3 crashes when it
// is assumed), so one tap is a 2x2 PCF.
Sampler createShadowCompareSampler(const Device& device, VkFormat depthFormat, const char* name);

} // namespace sw::vk
