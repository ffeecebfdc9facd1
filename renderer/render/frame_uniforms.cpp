#include "frame_uniforms.hpp"

#include "check.hpp"
#include "falloff_ramp.hpp"
#include "gpu_scene.hpp"
#include "light_sets.hpp"
#include "light_volume.hpp"
#include "normalization_cube.hpp"
#include "sampler.hpp"
#include "scene_bindings.h"

#include <cstring>

namespace sw::render {

FrameUniformRing::FrameUniformRing(vk::Context& context, const SceneLayouts& layouts, const vk::GpuImage& shadowMap,
                                   VkFormat shadowFormat, uint32_t framesInFlight)
    : context_(context) {
    const auto& device = context.device();
    shadowSampler_ = vk::createShadowCompareSampler(device, shadowFormat, "shadow compare sampler");
    normalizationCube_ = createNormalizationCube(context, 32);
    lightVolume_ = createLightVolume(context);
    falloffRamp_ = createFalloffRamp(context);
    lookupSampler_ = vk::createClampedSampler(device, VK_FILTER_LINEAR, "cube map and ramp sampler");
    // Past the light's radius on any axis (the volume's faces) the falloff is zero, not
    // the face's texels stretched on or repeated: a transparent black border.
    VkSamplerCreateInfo volumeInfo{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    volumeInfo.magFilter = volumeInfo.minFilter = VK_FILTER_LINEAR;
    volumeInfo.addressModeU = volumeInfo.addressModeV = volumeInfo.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER;
    volumeInfo.borderColor = VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK;
    volumeSampler_ = vk::createSampler(device, volumeInfo, "light volume sampler");
    const uint32_t count = framesInFlight;
    const VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, count},
                                          {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, count},
                                          {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, count * 4}};
    const std::vector<VkDescriptorSetLayout> setLayouts(count, layouts.frame.get());
    sets_ = vk::PooledSets(device, sizes, setLayouts, "frame set pool");
    // Frame and light uniforms share one buffer per slot: the frame's block, then one
    // light block per subset of the frame's lights, each at an aligned offset.
    const VkDeviceSize alignment = device.properties().limits.minUniformBufferOffsetAlignment;
    const auto aligned = [&](VkDeviceSize size) { return (size + alignment - 1) / alignment * alignment; };
    lightsOffset_ = aligned(sizeof(gpu::FrameUniforms));
    lightStride_ = aligned(sizeof(gpu::LightUniforms));
    for (uint32_t i = 0; i < count; ++i) {
        buffers_.emplace_back(device, context.allocator(), lightsOffset_ + lightStride_ * kLightSubsetCount,
                              VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, vk::MemoryUse::HostUpload,
                              "frame uniforms " + std::to_string(i));
        const VkDescriptorBufferInfo buffer{buffers_.back().get(), 0, sizeof(gpu::FrameUniforms)};
        const VkDescriptorImageInfo image{shadowSampler_.get(), shadowMap.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
        const VkDescriptorBufferInfo lights{buffers_.back().get(), lightsOffset_, sizeof(gpu::LightUniforms)};
        const VkDescriptorImageInfo cube{lookupSampler_.get(), normalizationCube_.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
        const VkDescriptorImageInfo volume{volumeSampler_.get(), lightVolume_.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
        const VkDescriptorImageInfo ramp{lookupSampler_.get(), falloffRamp_.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
        const auto bufferWrite = [&](uint32_t bindingIndex, VkDescriptorType type, const VkDescriptorBufferInfo* info) {
            return VkWriteDescriptorSet{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, sets_[i], bindingIndex, 0, 1, type,
                                        nullptr, info, nullptr};
        };
        const auto imageWrite = [&](uint32_t bindingIndex, const VkDescriptorImageInfo* info) {
            return VkWriteDescriptorSet{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, sets_[i], bindingIndex, 0, 1,
                                        VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, info, nullptr, nullptr};
        };
        const VkWriteDescriptorSet writes[SW_FRAME_BINDING_COUNT] = {
            bufferWrite(SW_FRAME_BINDING_UNIFORMS, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, &buffer),
            imageWrite(SW_FRAME_BINDING_SHADOW_MAP, &image),
            bufferWrite(SW_FRAME_BINDING_LIGHTS, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, &lights),
            imageWrite(SW_FRAME_BINDING_NORMALIZATION_CUBE, &cube),
            imageWrite(SW_FRAME_BINDING_LIGHT_VOLUME, &volume),
            imageWrite(SW_FRAME_BINDING_FALLOFF_RAMP, &ramp)};
        vkUpdateDescriptorSets(device.get(), SW_FRAME_BINDING_COUNT, writes, 0, nullptr);
        device.setName(sets_[i], "frame set " + std::to_string(i));
    }
}

void FrameUniformRing::write(uint32_t slot, const gpu::FrameUniforms& frame, const gpu::LightUniforms& lights) {
    const vk::GpuBuffer& buffer = buffers_.at(slot);
    std::memcpy(buffer.mapped(), &frame, sizeof frame);
    const auto subsets = lightSubsets(lights);
    for (uint32_t mask = 0; mask < kLightSubsetCount; ++mask)
        std::memcpy(static_cast<char*>(buffer.mapped()) + lightsOffset_ + lightStride_ * mask, &subsets[mask],
                    sizeof subsets[mask]);
    buffer.flush(context_.device());
}

void FrameUniformRing::bind(VkCommandBuffer cmd, VkPipelineLayout layout, uint32_t slot, uint32_t lightMask) const {
    const auto offset = static_cast<uint32_t>(lightStride_ * lightMask);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, SW_SET_FRAME, 1, &sets_.at(slot), 1, &offset);
}

} // namespace sw::render
