#include "layouts.hpp"

#include "check.hpp"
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
    frame = makeLayout(device,
                       {binding(0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, graphics),
                        binding(1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT),
                        // The lights that reach the draw (light_sets.hpp), at a dynamic offset; per vertex at ps1.1.
                        binding(2, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, graphics),
                        binding(3, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT),
                        binding(4, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT), // light volume
                        binding(5, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT)}, // falloff ramp
                       "frame set layout");
    material = makeLayout(device,
                          {binding(0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, graphics), // ps1.1 lights specular per vertex
                           binding(1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT),
                           binding(2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT),
                           binding(3, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT)},
                          "material set layout");
    const VkDescriptorSetLayout sets[] = {frame.get(), material.get()};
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
