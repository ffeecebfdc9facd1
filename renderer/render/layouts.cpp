#include "layouts.hpp"

#include "check.hpp"
#include "scene_bindings.h"
#include "shared_types.h"

#include <vector>

namespace sw::render {
namespace {

vk::DescriptorSetLayout makeLayout(const vk::Device& device, const std::vector<VkDescriptorSetLayoutBinding>& bindings,
                                   const char* name) {
    VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    info.bindingCount = static_cast<uint32_t>(bindings.size());
    info.pBindings = bindings.data();
    VkDescriptorSetLayout layout = VK_NULL_HANDLE;
    vk::check(vkCreateDescriptorSetLayout(device.get(), &info, nullptr, &layout), "vkCreateDescriptorSetLayout");
    device.setName(layout, name);
    return vk::DescriptorSetLayout(device.get(), layout);
}

VkDescriptorSetLayoutBinding binding(uint32_t index, VkDescriptorType type, VkShaderStageFlags stages) {
    return {index, type, 1, stages, nullptr};
}

} // namespace

SceneLayouts::SceneLayouts(const vk::Device& device) {
    const VkShaderStageFlags graphics = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
    const VkShaderStageFlags fragment = VK_SHADER_STAGE_FRAGMENT_BIT;
    const VkDescriptorType sampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    frame = makeLayout(device,
                       {binding(SW_FRAME_BINDING_UNIFORMS, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, graphics),
                        binding(SW_FRAME_BINDING_SHADOW_MAP, sampled, fragment),
                        // The lights that reach the draw (light_sets.hpp), at a dynamic offset; per vertex at ps1.1.
                        binding(SW_FRAME_BINDING_LIGHTS, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, graphics),
                        binding(SW_FRAME_BINDING_NORMALIZATION_CUBE, sampled, fragment),
                        binding(SW_FRAME_BINDING_LIGHT_VOLUME, sampled, fragment),
                        binding(SW_FRAME_BINDING_FALLOFF_RAMP, sampled, fragment)},
                       "frame set layout");
    material = makeLayout(device,
                          {// ps1.1 lights specular per vertex: the vertex stage reads the material too.
                           binding(SW_MATERIAL_BINDING_UNIFORMS, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, graphics),
                           binding(SW_MATERIAL_BINDING_BASE_COLOR, sampled, fragment),
                           binding(SW_MATERIAL_BINDING_NORMAL, sampled, fragment),
                           binding(SW_MATERIAL_BINDING_EMISSIVE, sampled, fragment)},
                          "material set layout");
    VkDescriptorSetLayout sets[2];
    sets[SW_SET_FRAME] = frame.get();
    sets[SW_SET_MATERIAL] = material.get();
    VkPushConstantRange push{graphics, 0, sizeof(gpu::DrawConstants)};
    VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    info.setLayoutCount = 2;
    info.pSetLayouts = sets;
    info.pushConstantRangeCount = 1;
    info.pPushConstantRanges = &push;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    vk::check(vkCreatePipelineLayout(device.get(), &info, nullptr, &layout), "vkCreatePipelineLayout");
    device.setName(layout, "scene pipeline layout");
    pipeline = vk::PipelineLayout(device.get(), layout);
}

} // namespace sw::render
