#pragma once
// Set 0 of every scene pipeline, one per frame in flight: the frame's uniforms, the sun's
// shadow map, a light block per subset of the frame's point lights (light_sets.hpp), and
// the lookup textures the tiers light with (the normalization cube, the light volume,
// the ramp's falloff).
#include "layouts.hpp"
#include "pooled_sets.hpp"
#include "resources.hpp"
#include "shared_types.h"

#include <vector>

namespace sw::render {

class FrameUniformRing {
public:
    FrameUniformRing(vk::Context& context, const SceneLayouts& layouts, const vk::GpuImage& shadowMap, VkFormat shadowFormat,
                     uint32_t framesInFlight);

    // Frame `slot`'s uniforms and its light blocks, written before its passes are recorded.
    void write(uint32_t slot, const gpu::FrameUniforms& frame, const gpu::LightUniforms& lights);
    // Binds frame `slot`'s set 0 with the block of the lights in `lightMask`.
    void bind(VkCommandBuffer cmd, VkPipelineLayout layout, uint32_t slot, uint32_t lightMask) const;

private:
    vk::Context& context_;
    vk::Sampler shadowSampler_;
    vk::GpuImage normalizationCube_;
    vk::GpuImage lightVolume_;
    vk::GpuImage falloffRamp_; // the ramp shader's falloff (falloff_ramp.hpp)
    vk::Sampler lookupSampler_; // linear, clamped: the normalization cube and the ramp
    vk::Sampler volumeSampler_; // linear, a black border: the light volume
    std::vector<vk::GpuBuffer> buffers_; // one per frame in flight
    VkDeviceSize lightsOffset_ = 0;
    VkDeviceSize lightStride_ = 0;
    vk::PooledSets sets_;
};

} // namespace sw::render
