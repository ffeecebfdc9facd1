#include "fullscreen.hpp"

#include "upload.hpp"

namespace sw::render {
namespace {
constexpr float kFullScreenTriangle[6] = {-1, -1, 3, -1, -1, 3};
} // namespace

FullScreenTriangle::FullScreenTriangle(vk::Context& context) : device_(context.device()) {
    vertices_ = vk::GpuBuffer(device_, context.allocator(), sizeof kFullScreenTriangle,
                              VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::DeviceLocal,
                              "full-screen triangle");
    context.uploader().toBuffer(vertices_, std::as_bytes(std::span(kFullScreenTriangle)));
    context.uploader().flush();
}

void FullScreenTriangle::bind(VkCommandBuffer cmd) const {
    const VkBuffer vertices = vertices_.get();
    const VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertices, &offset);
}

void FullScreenTriangle::draw(VkCommandBuffer cmd, const vk::GpuImage& target, VkPipeline pipeline, VkPipelineLayout layout,
                              VkDescriptorSet set, std::span<const std::byte> push) const {
    const VkExtent2D extent = target.extent();
    VkRenderingAttachmentInfo attachment{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    attachment.imageView = target.view();
    attachment.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    attachment.loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE; // every pixel is written
    attachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
    rendering.renderArea = {{0, 0}, extent};
    rendering.layerCount = 1;
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachments = &attachment;
    device_.fn().cmdBeginRendering(cmd, &rendering);
    const VkViewport viewport{0, 0, static_cast<float>(extent.width), static_cast<float>(extent.height), 0, 1};
    const VkRect2D scissor{{0, 0}, extent};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 0, 1, &set, 0, nullptr);
    vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                       static_cast<uint32_t>(push.size()), push.data());
    bind(cmd);
    vkCmdDraw(cmd, 3, 1, 0, 0);
    device_.fn().cmdEndRendering(cmd);
}

} // namespace sw::render
