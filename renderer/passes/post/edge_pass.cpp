#include "edge_pass.hpp"

#include "post_contracts.h"
#include "sampler.hpp"

#include <span>

namespace sw::render {
EdgePass::EdgePass(const PostEffectSetup& setup)
    : context_(setup.context), colorFormat_(setup.colorFormat), triangle_(setup.context) {
    const auto& device = context_.device();
    // Nearest: the taps sit on texel centres.
    sampler_ = vk::createClampedSampler(device, VK_FILTER_NEAREST, "edge pass sampler");
    const VkDescriptorSetLayoutBinding bindings[] = {
        {SW_EDGE_BINDING_COLOR, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
        {SW_EDGE_BINDING_DEPTH, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}};
    const VkPushConstantRange range{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(gpu::EdgePush)};
    set_ = vk::SingleSet(device, bindings, range, "edge pass set", {}, setup.framesInFlight);

    pipeline_ = FullScreenTriangle::pipeline(
        context_, set_.pipelineLayout.get(),
        setup.shaders.get({"post_edges.vert", shader::Stage::Vertex, {}, setup.tier}).module.get(),
        setup.shaders.get({"post_edges.frag", shader::Stage::Fragment, {}, setup.tier}).module.get(), colorFormat_,
        "edge post effect");
}

void EdgePass::declare(FrameState& frame) {
    graph::PassBuilder pass = frame.graph.addPass("edges", graph::PassKind::Graphics);
    const graph::ImageRef color = frame.color, depth = frame.depth;
    pass.sample(color);
    pass.sample(depth);
    frame.color = pass.color(frame.graph.createImage("edges colour", frame.sceneImage(colorFormat_)), graph::Load::Discard);
    frame.stats.postPasses++;
    pass.record([this, color, depth](graph::PassContext& context) {
        VkDescriptorImageInfo images[2];
        images[SW_EDGE_BINDING_COLOR] = {sampler_.get(), context.view(color), context.layout(color)};
        images[SW_EDGE_BINDING_DEPTH] = {sampler_.get(), context.view(depth), context.layout(depth)};
        const VkDescriptorSet set = set_.images(context_.device(), context.frameSlot(), images);
        const gpu::EdgePush push{{1.0f / static_cast<float>(context.area().width), 1.0f / static_cast<float>(context.area().height),
                                  0.0f, 0.0f},
                                 {kEdgeStrengths.colour, kEdgeStrengths.depth, 0.0f,
                                  kEdgeStrengths.colourThreshold * kEdgeStrengths.colour}};
        triangle_.draw(context.cmd(), pipeline_.get(), set_.pipelineLayout.get(), set, std::as_bytes(std::span(&push, 1)));
    });
}

} // namespace sw::render
