#include "edge_pass.hpp"

#include "barrier.hpp"
#include "check.hpp"
#include "graphics_pipeline.hpp"
#include "sampler.hpp"

#include <span>

namespace sw::render {
namespace {

struct EdgePush {
    float texel[4];  // 1/width, 1/height
    float params[4]; // kEdgeStrengths: colour, depth, -, colour threshold x colour
};

} // namespace

EdgePass::EdgePass(vk::Context& context, ShaderLibrary& shaders, tiers::Tier tier, VkFormat colorFormat)
    : context_(context), colorFormat_(colorFormat), triangle_(context) {
    const auto& device = context.device();

    // Nearest: the taps sit on texel centres.
    sampler_ = vk::createClampedSampler(device, VK_FILTER_NEAREST, "edge pass sampler");

    const VkDescriptorSetLayoutBinding bindings[] = {
        {0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},  // scene colour
        {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}}; // scene depth
    const VkPushConstantRange range{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(EdgePush)};
    set_ = vk::SingleSet(device, bindings, range, "edge pass set");

    const VkVertexInputBindingDescription binding = FullScreenTriangle::binding();
    const VkVertexInputAttributeDescription attribute = FullScreenTriangle::attribute();
    vk::GraphicsPipelineDesc desc;
    desc.layout = set_.pipelineLayout.get();
    desc.vertex = shaders.get({"post_edges.vert", shader::Stage::Vertex, {}, tier}).module.get();
    desc.fragment = shaders.get({"post_edges.frag", shader::Stage::Fragment, {}, tier}).module.get();
    desc.bindings = {&binding, 1};
    desc.attributes = {&attribute, 1};
    desc.cull = VK_CULL_MODE_NONE;
    desc.depthTest = desc.depthWrite = false;
    desc.color = colorFormat;
    desc.name = "edge post effect";
    pipeline_ = vk::createGraphicsPipeline(context, desc);
}

void EdgePass::setSources(const vk::GpuImage& color, const vk::GpuImage& depth, uint32_t width, uint32_t height) {
    const auto& device = context_.device();
    width_ = width;
    height_ = height;
    vk::ImageDesc desc;
    desc.format = colorFormat_;
    desc.width = width;
    desc.height = height;
    // Sampled too: the glow reads it when both effects are on.
    desc.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
    output_ = vk::GpuImage(device, context_.allocator(), desc, "scene colour with edges");
    const VkDescriptorImageInfo images[] = {{sampler_.get(), color.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL},
                                            {sampler_.get(), depth.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL}};
    VkWriteDescriptorSet writes[2]{};
    for (uint32_t i = 0; i < 2; ++i)
        writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, set_.set, i, 0, 1,
                     VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, &images[i], nullptr, nullptr};
    vkUpdateDescriptorSets(device.get(), 2, writes, 0, nullptr);
}

void EdgePass::record(VkCommandBuffer cmd, const vk::GpuImage& color, const vk::GpuImage& depth,
                      const vk::ImageState& depthBefore) {
    const auto& device = context_.device();
    vk::DebugLabel label(device, cmd, "edge pass");
    const vk::ImageState read{VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                              VK_ACCESS_2_SHADER_SAMPLED_READ_BIT};
    vk::imageBarrier(device, cmd, color.get(), VK_IMAGE_ASPECT_COLOR_BIT,
                     {VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                      VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT},
                     read);
    vk::imageBarrier(device, cmd, depth.get(), VK_IMAGE_ASPECT_DEPTH_BIT, depthBefore, read);
    // The output was last read by the previous frame's copy or blit, or its glow.
    vk::imageBarrier(device, cmd, output_.get(), VK_IMAGE_ASPECT_COLOR_BIT,
                     {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                      VK_ACCESS_2_NONE},
                     {VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                      VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT});
    const EdgePush push{{1.0f / static_cast<float>(width_), 1.0f / static_cast<float>(height_), 0.0f, 0.0f},
                        {kEdgeStrengths.colour, kEdgeStrengths.depth, 0.0f,
                         kEdgeStrengths.colourThreshold * kEdgeStrengths.colour}};
    triangle_.draw(cmd, output_, pipeline_.get(), set_.pipelineLayout.get(), set_.set, std::as_bytes(std::span(&push, 1)));
}

} // namespace sw::render
