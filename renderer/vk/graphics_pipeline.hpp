#pragma once
// One builder for every graphics pipeline: dynamic rendering, dynamic viewport and
// scissor, one colour attachment at most. Callers state what differs (shaders, vertex
// input, culling, depth, blending) and nothing else. The context's store keeps each one:
// a description asked for again gets the pipeline made the first time.
#include "context.hpp"

#include <span>

namespace sw::vk {

enum class Blend {
    Opaque,
    Additive,             // ONE, ONE: order-independent light and effects
    PremultipliedAlpha,   // ONE, ONE_MINUS_SRC_ALPHA
    Multiply,             // DST_COLOR, ZERO: a transmittance over what is drawn (stains)
};

struct DepthBias {
    float constant = 0.0f;
    float slope = 0.0f;
};

struct GraphicsPipelineDesc {
    VkPipelineLayout layout = VK_NULL_HANDLE;
    ShaderCode vertex;
    ShaderCode fragment; // none: depth only
    std::span<const VkVertexInputBindingDescription> bindings;
    std::span<const VkVertexInputAttributeDescription> attributes;
    VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    VkCullModeFlags cull = VK_CULL_MODE_BACK_BIT;
    bool depthTest = true;
    bool depthWrite = true;
    const DepthBias* depthBias = nullptr; // none: no bias
    Blend blend = Blend::Opaque;
    VkFormat color = VK_FORMAT_UNDEFINED; // none: no colour attachment
    VkFormat depth = VK_FORMAT_UNDEFINED;
    const char* name = "";
};

StoredPipeline createGraphicsPipeline(Context& context, const GraphicsPipelineDesc& desc);

} // namespace sw::vk
