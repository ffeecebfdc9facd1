#include "glow_pass.hpp"

#include "post_contracts.h"
#include "sampler.hpp"

#include <vector>

namespace sw::render {
namespace {

constexpr const char* kFragments[] = {"post_glow_bright.frag", "post_glow_blur.frag", "post_glow_blur.frag",
                                      "post_glow_combine.frag"};
constexpr const char* kNames[] = {"glow bright", "glow blur across", "glow blur down", "glow combine"};

} // namespace

bool tierHasGlow(tiers::Tier tier) { return tier != tiers::Tier::PS11; }

GlowPass::GlowPass(const PostEffectSetup& setup)
    : context_(setup.context), colorFormat_(setup.colorFormat), triangle_(setup.context) {
    const auto& device = context_.device();
    sampler_ = vk::createClampedSampler(device, VK_FILTER_LINEAR, "glow sampler"); // bilinear: the downsample averages
    const VkPushConstantRange range{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(gpu::GlowPush)};
    const VkDescriptorSetLayoutBinding two[] = {
        {SW_GLOW_BINDING_SOURCE, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
        {SW_GLOW_BINDING_GLOW, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}};
    const VkShaderModule vertex = setup.shaders.get({"post_fullscreen.vert", shader::Stage::Vertex, {}, setup.tier}).module.get();
    for (int s = 0; s < kSteps; ++s) {
        // The combine pass reads the frame and the glow; the others one image.
        sets_[s] = vk::SingleSet(device, {two, s == Combine ? 2u : 1u}, range, kNames[s], {}, setup.framesInFlight);
        pipelines_[s] = FullScreenTriangle::pipeline(
            context_, sets_[s].pipelineLayout.get(), vertex,
            setup.shaders.get({kFragments[s], shader::Stage::Fragment, {}, setup.tier}).module.get(), colorFormat_, kNames[s]);
    }
}

graph::ImageRef GlowPass::step(FrameState& frame, Step which, std::span<const graph::ImageRef> sources,
                               graph::ImageRef target, glm::vec2 texelStep) {
    graph::PassBuilder pass = frame.graph.addPass(kNames[which], graph::PassKind::Graphics);
    for (const graph::ImageRef& source : sources) pass.sample(source);
    const graph::ImageRef written = pass.color(target, graph::Load::Discard);
    pass.record([this, which, inputs = std::vector<graph::ImageRef>(sources.begin(), sources.end()),
                 texelStep](graph::PassContext& context) {
        std::vector<VkDescriptorImageInfo> images;
        for (const graph::ImageRef& input : inputs)
            images.push_back({sampler_.get(), context.view(input), context.layout(input)});
        const VkDescriptorSet set = sets_[which].images(context_.device(), context.frameSlot(), images);
        const gpu::GlowPush push{{texelStep.x, texelStep.y, 0.0f, 0.0f},
                                 {kGlowSettings.threshold, kGlowSettings.strength, 0.0f, 0.0f}};
        triangle_.draw(context.cmd(), pipelines_[which].get(), sets_[which].pipelineLayout.get(), set,
                       std::as_bytes(std::span(&push, 1)));
    });
    return written;
}

void GlowPass::declare(FrameState& frame) {
    graph::GraphBuilder& graph = frame.graph;
    const graph::ImageInfo halfSize = frame.sceneImage(colorFormat_, 0.5f);
    graph::ImageRef half = graph.createImage("glow half", halfSize);
    graph::ImageRef blurred = graph.createImage("glow blurred across", halfSize);
    const VkExtent2D extent = graph.extentOf(halfSize);
    const glm::vec2 texel(kGlowSettings.spacing / static_cast<float>(extent.width),
                          kGlowSettings.spacing / static_cast<float>(extent.height));
    const graph::ImageRef scene = frame.color;
    // Each step's sources are bound in SW_GLOW_BINDING_* order.
    half = step(frame, Bright, std::span(&scene, 1), half, {0.0f, 0.0f});
    blurred = step(frame, BlurAcross, std::span(&half, 1), blurred, {texel.x, 0.0f});
    half = step(frame, BlurDown, std::span(&blurred, 1), half, {0.0f, texel.y});
    const graph::ImageRef combined[] = {scene, half};
    frame.color = step(frame, Combine, combined, graph.createImage("glow colour", frame.sceneImage(colorFormat_)), {0.0f, 0.0f});
    frame.stats.postPasses++;
}

} // namespace sw::render
