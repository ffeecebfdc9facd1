#include "fullscreen.hpp"

#include "graphics_pipeline.hpp"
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

vk::StoredPipeline FullScreenTriangle::pipeline(vk::Context& context, VkPipelineLayout layout, vk::ShaderCode vertex,
                                          vk::ShaderCode fragment, VkFormat color, const char* name) {
    const VkVertexInputBindingDescription vertices = binding();
    const VkVertexInputAttributeDescription position = attribute();
    vk::GraphicsPipelineDesc desc;
    desc.layout = layout;
    desc.vertex = vertex;
    desc.fragment = fragment;
    desc.bindings = {&vertices, 1};
    desc.attributes = {&position, 1};
    desc.cull = VK_CULL_MODE_NONE;
    desc.depthTest = desc.depthWrite = false;
    desc.color = color;
    desc.name = name;
    return vk::createGraphicsPipeline(context, desc);
}

void FullScreenTriangle::bind(VkCommandBuffer cmd) const {
    const VkBuffer vertices = vertices_.get();
    const VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertices, &offset);
}

void FullScreenTriangle::draw(VkCommandBuffer cmd, VkPipeline pipeline, VkPipelineLayout layout, VkDescriptorSet set,
                              std::span<const std::byte> push) const {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 0, 1, &set, 0, nullptr);
    vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                       static_cast<uint32_t>(push.size()), push.data());
    bind(cmd);
    vkCmdDraw(cmd, 3, 1, 0, 0);
}

} // namespace sw::render
