#pragma once
// Samplers made, checked and named in one place.
#include "device.hpp"

namespace sw::vk {

Sampler createSampler(const Device& device, const VkSamplerCreateInfo& info, const char* name);
// One mip level, clamped to the edge on every axis: the samplers of render targets,
// font atlases and simulation displays.
Sampler createClampedSampler(const Device& device, VkFilter filter, const char* name);

} // namespace sw::vk
