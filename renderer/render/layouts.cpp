#include "layouts.hpp"

#include "scene_bindings.h"
#include "shared_types.h"

namespace sw::render {
namespace {

VkDescriptorSetLayoutBinding binding(uint32_t index, VkDescriptorType type, VkShaderStageFlags stages) {
    return {index, type, 1, stages, nullptr};
}

} // namespace

SceneLayouts::SceneLayouts(vk::Context& context) {
    vk::PipelineStore& store = context.pipelines();
    const VkShaderStageFlags graphics = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
    const VkShaderStageFlags fragment = VK_SHADER_STAGE_FRAGMENT_BIT;
    const VkDescriptorType sampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    const VkDescriptorSetLayoutBinding frameBindings[] = {
        binding(SW_FRAME_BINDING_UNIFORMS, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, graphics),
        binding(SW_FRAME_BINDING_SHADOW_MAP, sampled, fragment),
        // The lights that reach the draw (light_sets.hpp), at a dynamic offset; per vertex at ps1.1.
        binding(SW_FRAME_BINDING_LIGHTS, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, graphics),
        binding(SW_FRAME_BINDING_NORMALIZATION_CUBE, sampled, fragment),
        binding(SW_FRAME_BINDING_LIGHT_VOLUME, sampled, fragment),
        binding(SW_FRAME_BINDING_FALLOFF_RAMP, sampled, fragment)};
    frame = store.setLayout(frameBindings, "frame set layout");
    const VkDescriptorSetLayoutBinding materialBindings[] = {
        // ps1.1 lights specular per vertex: the vertex stage reads the material too.
        binding(SW_MATERIAL_BINDING_UNIFORMS, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, graphics),
        binding(SW_MATERIAL_BINDING_BASE_COLOR, sampled, fragment),
        binding(SW_MATERIAL_BINDING_NORMAL, sampled, fragment),
        binding(SW_MATERIAL_BINDING_EMISSIVE, sampled, fragment)};
    material = store.setLayout(materialBindings, "material set layout");
    VkDescriptorSetLayout sets[2];
    sets[SW_SET_FRAME] = frame.get();
    sets[SW_SET_MATERIAL] = material.get();
    const VkPushConstantRange push{graphics, 0, sizeof(gpu::DrawConstants)};
    pipeline = store.pipelineLayout(sets, {&push, 1}, "scene pipeline layout");
}

} // namespace sw::render
