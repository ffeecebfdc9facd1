#include "glow_pass.hpp"

#include "post_contracts.h"
#include "sampler.hpp"

namespace sw::render {
namespace {

constexpr const char* kFragments[] = {"post_glow_bright.frag", "post_glow_blur.frag", "post_glow_blur.frag"};
constexpr const char* kNames[] = {"glow bright", "glow blur across", "glow blur down"};

} // namespace

bool tierHasGlow(tiers::Tier tier) { return tier != tiers::Tier::PS11; }

GlowPass::GlowPass(const PostEffectSetup& setup)
    : context_(setup.context), colorFormat_(setup.colorFormat), triangle_(setup.context) {
    const auto& device = context_.device();
    sampler_ = vk::createClampedSampler(device, VK_FILTER_LINEAR, "glow sampler"); // bilinear: the downsample averages
    const VkPushConstantRange range{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(gpu::GlowPush)};
    const VkDescriptorSetLayoutBinding source{SW_GLOW_BINDING_SOURCE, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
                                              VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
    // A copy per step of a frame in flight.
    set_ = vk::SingleSet(context_, std::span(&source, 1), range, "glow set", {}, kSteps * setup.framesInFlight);
    const vk::ShaderCode vertex = setup.shaders.get({"post_fullscreen.vert", shader::Stage::Vertex, {}, setup.tier}).code();
    for (int s = 0; s < kSteps; ++s)
        pipelines_[s] = FullScreenTriangle::pipeline(
            context_, set_.pipelineLayout.get(), vertex,
            setup.shaders.get({kFragments[s], shader::Stage::Fragment, {}, setup.tier}).code(), colorFormat_, kNames[s]);
}

graph::ImageRef GlowPass::step(FrameState& frame, Step which, graph::ImageRef source, graph::ImageRef target,
                               glm::vec2 texelStep) {
    graph::PassBuilder pass = frame.graph.addPass(kNames[which], graph::PassKind::Graphics);
    pass.sample(source);
    const graph::ImageRef written = pass.color(target, graph::Load::Discard);
    pass.record([this, which, source, texelStep](graph::PassContext& context) {
        const VkDescriptorImageInfo image{sampler_.get(), context.view(source), context.layout(source)};
        const VkDescriptorSet set = set_.images(context_.device(), context.frameSlot() * kSteps + which, std::span(&image, 1));
        const gpu::GlowPush push{{texelStep.x, texelStep.y, 0.0f, 0.0f}, {kGlowSettings.threshold, 0.0f, 0.0f, 0.0f}};
        triangle_.draw(context.cmd(), pipelines_[which].get(), set_.pipelineLayout.get(), set, std::as_bytes(std::span(&push, 1)));
    });
    return written;
}

void GlowPass::declare(FrameState& frame, CompositeTerms& terms) {
    graph::GraphBuilder& graph = frame.graph;
    graph::ImageInfo small = frame.sceneImage(colorFormat_, kGlowSettings.resolution);
    graph::ImageRef blurred = graph.createImage("glow blurred across", small);
    small.rawView = true; // the composite reads the blurred glow without the sRGB decode
    graph::ImageRef glow = graph.createImage("glow", small);
    const VkExtent2D frameExtent = graph.extentOf(frame.sceneImage(colorFormat_));
    const VkExtent2D extent = graph.extentOf(small);
    const glm::vec2 texel(kGlowSettings.spacing / static_cast<float>(extent.width),
                          kGlowSettings.spacing / static_cast<float>(extent.height));
    // The bright pass steps one of the frame's texels from the centre of each 4x4 block.
    glow = step(frame, Bright, frame.color, glow,
                {1.0f / static_cast<float>(frameExtent.width), 1.0f / static_cast<float>(frameExtent.height)});
    blurred = step(frame, BlurAcross, glow, blurred, {texel.x, 0.0f});
    terms.glow = step(frame, BlurDown, blurred, glow, {0.0f, texel.y});
}

} // namespace sw::render
