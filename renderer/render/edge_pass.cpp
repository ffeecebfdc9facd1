#include "edge_pass.hpp"

#include "barrier.hpp"
#include "check.hpp"
#include "graphics_pipeline.hpp"
#include "sampler.hpp"
#include "upload.hpp"

#include <span>

namespace sw::render {
namespace {

constexpr float kFullScreenTriangle[6] = {-1, -1, 3, -1, -1, 3};

struct EdgePush {
    float texel[4];  // 1/width, 1/height
    float params[4]; // kEdgeStrengths: colour, depth, -, colour threshold x colour
};

} // namespace

EdgePass::EdgePass(vk::Context& context, ShaderLibrary& shaders, tiers::Tier tier, VkFormat colorFormat)
    : context_(context), colorFormat_(colorFormat) {
    const auto& device = context.device();
    triangle_ = vk::GpuBuffer(device, context.allocator(), sizeof kFullScreenTriangle,
                              VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::DeviceLocal,
                              "edge pass triangle");
    context.uploader().toBuffer(triangle_, std::as_bytes(std::span(kFullScreenTriangle)));
    context.uploader().flush();

    // Nearest: the taps sit on texel centres.
    sampler_ = vk::createClampedSampler(device, VK_FILTER_NEAREST, "edge pass sampler");

    const VkDescriptorSetLayoutBinding bindings[] = {
        {0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},  // scene colour
        {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}}; // scene depth
    const VkPushConstantRange range{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(EdgePush)};
    set_ = vk::SingleSet(device, bindings, range, "edge pass set");

    const VkVertexInputBindingDescription binding{0, 2 * sizeof(float), VK_VERTEX_INPUT_RATE_VERTEX};
    const VkVertexInputAttributeDescription attribute{0, 0, VK_FORMAT_R32G32_SFLOAT, 0};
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
    desc.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    output_ = vk::GpuImage(device, context_.allocator(), desc, "scene colour with edges");
    const VkDescriptorImageInfo images[] = {{sampler_.get(), color.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL},
                                            {sampler_.get(), depth.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL}};
    VkWriteDescriptorSet writes[2]{};
    for (uint32_t i = 0; i < 2; ++i)
        writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, set_.set, i, 0, 1,
                     VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, &images[i], nullptr, nullptr};
    vkUpdateDescriptorSets(device.get(), 2, writes, 0, nullptr);
}

void EdgePass::record(VkCommandBuffer cmd, const vk::GpuImage& color, const vk::GpuImage& depth) {
    const auto& device = context_.device();
    vk::DebugLabel label(device, cmd, "edge pass");
    const vk::ImageState read{VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                              VK_ACCESS_2_SHADER_SAMPLED_READ_BIT};
    vk::imageBarrier(device, cmd, color.get(), VK_IMAGE_ASPECT_COLOR_BIT,
                     {VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                      VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT},
                     read);
    vk::imageBarrier(device, cmd, depth.get(), VK_IMAGE_ASPECT_DEPTH_BIT,
                     {VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                      VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                      VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT},
                     read);
    // The output was last read by the previous frame's copy or blit.
    vk::imageBarrier(device, cmd, output_.get(), VK_IMAGE_ASPECT_COLOR_BIT,
                     {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_NONE},
                     {VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                      VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT});
    VkRenderingAttachmentInfo attachment{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    attachment.imageView = output_.view();
    attachment.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    attachment.loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE; // every pixel is written
    attachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
    rendering.renderArea = {{0, 0}, {width_, height_}};
    rendering.layerCount = 1;
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachments = &attachment;
    device.fn().cmdBeginRendering(cmd, &rendering);
    const VkViewport viewport{0, 0, static_cast<float>(width_), static_cast<float>(height_), 0, 1};
    const VkRect2D scissor{{0, 0}, {width_, height_}};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.get());
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, set_.pipelineLayout.get(), 0, 1, &set_.set, 0, nullptr);
    const EdgePush push{{1.0f / static_cast<float>(width_), 1.0f / static_cast<float>(height_), 0.0f, 0.0f},
                        {kEdgeStrengths.colour, kEdgeStrengths.depth, 0.0f,
                         kEdgeStrengths.colourThreshold * kEdgeStrengths.colour}};
    vkCmdPushConstants(cmd, set_.pipelineLayout.get(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                       sizeof push, &push);
    const VkBuffer vertices = triangle_.get();
    const VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertices, &offset);
    vkCmdDraw(cmd, 3, 1, 0, 0);
    device.fn().cmdEndRendering(cmd);
}

} // namespace sw::render
