#include "upscale_pass.hpp"

#include "post_contracts.h"
#include "sampler.hpp"

namespace sw::render {

UpscalePass::UpscalePass(vk::Context& context, ShaderLibrary& shaders, tiers::Tier tier, VkFormat colorFormat,
                         uint32_t framesInFlight)
    : context_(context), colorFormat_(colorFormat), triangle_(context) {
    const auto& device = context_.device();
    // Bilinear, clamped: the Catmull-Rom taps lean on the filter to merge texel pairs.
    sampler_ = vk::createClampedSampler(device, VK_FILTER_LINEAR, "upscale sampler");
    const VkDescriptorSetLayoutBinding binding{SW_UPSCALE_BINDING_FRAME, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
                                               VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
    const VkPushConstantRange range{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(gpu::UpscalePush)};
    set_ = vk::SingleSet(context_, {&binding, 1u}, range, "upscale set", {}, framesInFlight);
    pipeline_ = FullScreenTriangle::pipeline(
        context_, set_.pipelineLayout.get(), shaders.get({"post_fullscreen.vert", shader::Stage::Vertex, {}, tier}).code(),
        shaders.get({"post_upscale.frag", shader::Stage::Fragment, {}, tier}).code(), colorFormat_, "upscale");
}

void UpscalePass::declare(FrameState& frame) {
    graph::PassBuilder pass = frame.graph.addPass("upscale", graph::PassKind::Graphics);
    const graph::ImageRef source = frame.color;
    pass.sample(source);
    frame.color = pass.color(frame.graph.createImage("upscaled colour", {colorFormat_}), graph::Load::Discard);
    frame.extent = frame.graph.extentOf({colorFormat_}); // the output's
    pass.record([this, source](graph::PassContext& context) {
        const VkExtent2D size = context.extent(source);
        const VkDescriptorImageInfo image{sampler_.get(), context.view(source), context.layout(source)};
        const VkDescriptorSet set = set_.images(context_.device(), context.frameSlot(), {&image, 1});
        const gpu::UpscalePush push{glm::vec4(static_cast<float>(size.width), static_cast<float>(size.height),
                                              1.0f / static_cast<float>(size.width), 1.0f / static_cast<float>(size.height))};
        triangle_.draw(context.cmd(), pipeline_.get(), set_.pipelineLayout.get(), set, std::as_bytes(std::span(&push, 1)));
    });
}

} // namespace sw::render
