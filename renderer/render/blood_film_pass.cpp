#include "blood_film_pass.hpp"

#include "graphics_pipeline.hpp"
#include "sampler.hpp"
#include "scene.hpp"
#include "shared_types.h"

#include <cstddef>
#include <vector>

namespace sw::render {
namespace {

vk::Pipeline buildPipeline(vk::Context& context, VkPipelineLayout layout, VkShaderModule vertex, VkShaderModule fragment,
                           bool gloss, const TargetFormats& formats, const char* name) {
    const VkVertexInputBindingDescription binding{0, sizeof(scene::Vertex), VK_VERTEX_INPUT_RATE_VERTEX};
    std::vector<VkVertexInputAttributeDescription> attributes{
        {0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(scene::Vertex, position)},
        {4, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(scene::Vertex, atlasUv)}};
    if (gloss) {
        attributes.push_back({1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(scene::Vertex, normal)});
        attributes.push_back({2, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(scene::Vertex, tangent)});
    }
    vk::GraphicsPipelineDesc desc;
    desc.layout = layout;
    desc.vertex = vertex;
    desc.fragment = fragment;
    desc.bindings = {&binding, 1};
    desc.attributes = attributes;
    desc.depthWrite = false;
    desc.depthBias = &kRedrawDepthBias;
    desc.blend = gloss ? vk::Blend::Additive : vk::Blend::Multiply;
    desc.color = formats.color;
    desc.depth = formats.depth;
    desc.name = name;
    return vk::createGraphicsPipeline(context, desc);
}

} // namespace

BloodFilmPass::BloodFilmPass(vk::Context& context, ShaderLibrary& shaders, tiers::Tier tier, const SceneLayouts& layouts,
                             const TargetFormats& formats, VkImageView display) {
    const auto& device = context.device();
    // Linear and clamped: the film's edges are soft, and the atlas does not wrap.
    sampler_ = vk::createClampedSampler(device, VK_FILTER_LINEAR, "blood film sampler");

    const VkDescriptorSetLayoutBinding bindings[] = {
        {0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}};
    // The scene's push constants and frame set (set 0), so what the lit pass bound stays valid.
    const VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(gpu::DrawConstants)};
    const VkDescriptorSetLayout frame = layouts.frame.get();
    set_ = vk::SingleSet(device, bindings, push, "blood film set", {&frame, 1});
    const VkDescriptorImageInfo image{sampler_.get(), display, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    write.dstSet = set_.set;
    write.dstBinding = 0;
    write.descriptorCount = 1;
    write.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    write.pImageInfo = &image;
    vkUpdateDescriptorSets(device.get(), 1, &write, 0, nullptr);

    const VkPipelineLayout layout = set_.pipelineLayout.get();
    stain_ = buildPipeline(context, layout, shaders.get({"blood_film.vert", shader::Stage::Vertex, {}, tier}).module.get(),
                           shaders.get({"blood_stain.frag", shader::Stage::Fragment, {}, tier}).module.get(), false,
                           formats, "blood stain");
    if (tier != tiers::Tier::PS11) {
        const std::vector<shader::Define> gloss{{"BLOOD_GLOSS", ""}};
        gloss_ = buildPipeline(context, layout, shaders.get({"blood_film.vert", shader::Stage::Vertex, gloss, tier}).module.get(),
                               shaders.get({"blood_gloss.frag", shader::Stage::Fragment, gloss, tier}).module.get(), true,
                               formats, "blood gloss");
    }
}

void BloodFilmPass::bind(VkCommandBuffer cmd, VkPipeline pipeline) const {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, set_.pipelineLayout.get(), 1, 1, &set_.set, 0, nullptr);
}

} // namespace sw::render
