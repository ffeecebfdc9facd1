#include "overlay_pass.hpp"

#include "overlay_font.hpp"

#include "check.hpp"
#include "graphics_pipeline.hpp"
#include "overlay_contract.h"
#include "sampler.hpp"
#include "upload.hpp"

#include <algorithm>
#include <cstring>

namespace sw::render {
namespace {

constexpr float kCorners[8] = {0, 0, 1, 0, 0, 1, 1, 1}; // a 4-vertex strip

} // namespace

OverlayPass::OverlayPass(vk::Context& context, ShaderLibrary& shaders, tiers::Tier tier, VkFormat colorFormat,
                         VkFormat depthFormat, uint32_t framesInFlight)
    : context_(context) {
    const auto& device = context.device();
    vk::ImageDesc atlasDesc;
    atlasDesc.format = VK_FORMAT_R8G8B8A8_UNORM;
    atlasDesc.width = FontAtlasLayout::kWidth;
    atlasDesc.height = FontAtlasLayout::kHeight;
    atlasDesc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    atlas_ = vk::GpuImage(device, context.allocator(), atlasDesc, "overlay font atlas");
    corners_ = vk::GpuBuffer(device, context.allocator(), sizeof kCorners,
                             VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                             vk::MemoryUse::DeviceLocal, "overlay quad corners");
    {
        const std::vector<uint8_t> texels = fontAtlasTexels();
        const std::span<const std::byte> level = std::as_bytes(std::span(texels));
        context.uploader().toImage(atlas_, std::span(&level, 1));
        context.uploader().toBuffer(corners_, std::as_bytes(std::span(kCorners)));
        context.uploader().flush();
    }
    for (uint32_t i = 0; i < framesInFlight; ++i)
        instances_.emplace_back(device, context.allocator(), VkDeviceSize{kMaxQuads} * sizeof(OverlayQuad),
                                VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vk::MemoryUse::HostUpload,
                                "overlay quads " + std::to_string(i));

    // Nearest: the font is pixel art drawn at whole multiples of its size.
    sampler_ = vk::createClampedSampler(device, VK_FILTER_NEAREST, "overlay sampler");
    const VkSampler sampler = sampler_.get();

    const VkDescriptorSetLayoutBinding binding{SW_OVERLAY_BINDING_FONT, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
                                               VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
    set_ = vk::SingleSet(context, {&binding, 1}, {VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(gpu::OverlayPush)}, "overlay set");
    const VkDescriptorImageInfo image{sampler, atlas_.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    write.dstSet = set_.set;
    write.dstBinding = SW_OVERLAY_BINDING_FONT;
    write.descriptorCount = 1;
    write.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    write.pImageInfo = &image;
    vkUpdateDescriptorSets(device.get(), 1, &write, 0, nullptr);

    const VkVertexInputBindingDescription bindings[] = {{0, 2 * sizeof(float), VK_VERTEX_INPUT_RATE_VERTEX},
                                                        {1, sizeof(OverlayQuad), VK_VERTEX_INPUT_RATE_INSTANCE}};
    const VkVertexInputAttributeDescription attributes[] = {
        {0, 0, VK_FORMAT_R32G32_SFLOAT, 0},
        {1, 1, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(OverlayQuad, x)},
        {2, 1, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(OverlayQuad, u0)},
        {3, 1, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(OverlayQuad, r)}};
    vk::GraphicsPipelineDesc desc;
    desc.layout = set_.pipelineLayout.get();
    desc.vertex = shaders.get({"overlay.vert", shader::Stage::Vertex, {}, tier}).code();
    desc.fragment = shaders.get({"overlay.frag", shader::Stage::Fragment, {}, tier}).code();
    desc.bindings = bindings;
    desc.attributes = attributes;
    desc.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_STRIP;
    desc.cull = VK_CULL_MODE_NONE;
    desc.depthTest = desc.depthWrite = false; // the overlay covers everything
    desc.blend = vk::Blend::PremultipliedAlpha;
    desc.color = colorFormat;
    desc.depth = depthFormat;
    desc.name = "overlay";
    pipeline_ = vk::createGraphicsPipeline(context, desc);
}

void OverlayPass::declare(FrameState& frame, const OverlayList& list) {
    if (list.empty()) return;
    graph::PassBuilder pass = frame.graph.addPass("overlay", graph::PassKind::Graphics);
    frame.color = pass.color(frame.color);
    pass.record([this, list](graph::PassContext& context) { record(context.cmd(), context.frameSlot(), context.area(), list); });
}

void OverlayPass::record(VkCommandBuffer cmd, uint32_t slotIndex, VkExtent2D target, const OverlayList& list) {
    if (list.empty() || target.width == 0 || target.height == 0) return;
    const vk::GpuBuffer& buffer = instances_.at(slotIndex % instances_.size());
    const size_t count = std::min<size_t>(list.quads().size(), kMaxQuads);
    dropped_ += list.quads().size() - count;
    std::memcpy(buffer.mapped(), list.quads().data(), count * sizeof(OverlayQuad));
    buffer.flush(context_.device());
    const gpu::OverlayPush push{{2.0f / static_cast<float>(target.width), 2.0f / static_cast<float>(target.height), -1.0f, -1.0f}};
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.get());
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, set_.pipelineLayout.get(), 0, 1, &set_.set, 0, nullptr);
    vkCmdPushConstants(cmd, set_.pipelineLayout.get(), VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof push, &push);
    const VkBuffer buffers[] = {corners_.get(), buffer.get()};
    const VkDeviceSize offsets[] = {0, 0};
    vkCmdBindVertexBuffers(cmd, 0, 2, buffers, offsets);
    vkCmdDraw(cmd, 4, static_cast<uint32_t>(count), 0, 0);
}

} // namespace sw::render
