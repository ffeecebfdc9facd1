#pragma once
// What every post effect shares: a full-screen triangle, drawn with one pipeline and one
// set inside the rendering the frame graph began over the pass's target.
#include "context.hpp"
#include "handle.hpp"
#include "resources.hpp"

#include <span>

namespace sw::render {

class FullScreenTriangle {
public:
    explicit FullScreenTriangle(vk::Context& context);

    // The vertex input of the triangle: location 0, a vec2 in clip space.
    static VkVertexInputBindingDescription binding() { return {0, 2 * sizeof(float), VK_VERTEX_INPUT_RATE_VERTEX}; }
    static VkVertexInputAttributeDescription attribute() { return {0, 0, VK_FORMAT_R32G32_SFLOAT, 0}; }

    // The pipeline of one full-screen step: the triangle's vertex input, no culling, no
    // depth, one colour attachment of `color`.
    static vk::StoredPipeline pipeline(vk::Context& context, VkPipelineLayout layout, vk::ShaderCode vertex,
                                 vk::ShaderCode fragment, VkFormat color, const char* name);

    // Binds the triangle's vertices, for a pass that begins its own rendering (vkCmdDraw 3).
    void bind(VkCommandBuffer cmd) const;

    void draw(VkCommandBuffer cmd, VkPipeline pipeline, VkPipelineLayout layout, VkDescriptorSet set,
              std::span<const std::byte> push) const;

private:
    const vk::Device& device_;
    vk::GpuBuffer vertices_;
};

} // namespace sw::render
