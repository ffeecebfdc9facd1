#include "composite_pass.hpp"

#include "edge_pass.hpp"
#include "glow_pass.hpp"
#include "post_contracts.h"
#include "sampler.hpp"

#include <array>
#include <span>
#include <string>
#include <vector>

namespace sw::render {
namespace {

constexpr uint32_t kEdges = 1u << 0, kGlow = 1u << 1, kGrade = 1u << 2;
constexpr uint32_t kMostPasses = 3; // ps1.1: a pass per term

std::vector<shader::Define> definesOf(uint32_t variant) {
    return {{"COMPOSITE_EDGES", variant & kEdges ? "1" : "0"},
            {"COMPOSITE_GLOW", variant & kGlow ? "1" : "0"},
            {"COMPOSITE_GRADE", variant & kGrade ? "1" : "0"}};
}

} // namespace

CompositePass::CompositePass(vk::Context& context, ShaderLibrary& shaders, tiers::Tier tier, VkFormat colorFormat,
                             uint32_t framesInFlight)
    : context_(context), shaders_(shaders), tier_(tier), colorFormat_(colorFormat), triangle_(context) {
    const auto& device = context_.device();
    // Nearest for the frame and its depth: every tap sits on a texel centre. Bilinear for
    // the quarter-size glow brought back up and for the grade's table.
    nearest_ = vk::createClampedSampler(device, VK_FILTER_NEAREST, "post composite nearest sampler");
    linear_ = vk::createClampedSampler(device, VK_FILTER_LINEAR, "post composite linear sampler");
    std::array<VkDescriptorSetLayoutBinding, SW_COMPOSITE_BINDINGS> bindings{};
    for (uint32_t b = 0; b < SW_COMPOSITE_BINDINGS; ++b)
        bindings[b] = {b, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
    const VkPushConstantRange range{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(gpu::CompositePush)};
    // A set copy per pass of a frame in flight (ps1.1 runs a pass per term).
    set_ = vk::SingleSet(context_, bindings, range, "post composite set", {}, kMostPasses * framesInFlight);
}

const vk::StoredPipeline& CompositePass::pipeline(Variant variant) {
    auto found = pipelines_.find(variant);
    if (found != pipelines_.end()) return found->second;
    const std::vector<shader::Define> defines = definesOf(variant);
    const std::string name = "post composite " + std::to_string(variant);
    return pipelines_
        .emplace(variant, FullScreenTriangle::pipeline(
                              context_, set_.pipelineLayout.get(),
                              shaders_.get({"post_composite.vert", shader::Stage::Vertex, defines, tier_}).code(),
                              shaders_.get({"post_composite.frag", shader::Stage::Fragment, defines, tier_}).code(),
                              colorFormat_, name.c_str()))
        .first->second;
}

void CompositePass::declare(FrameState& frame, const CompositeTerms& terms) {
    const Variant all = (terms.edges ? kEdges : 0u) | (terms.glow ? kGlow : 0u) | (terms.grade ? kGrade : 0u);
    if (all == 0) return;
    if (tier_ != tiers::Tier::PS11) {
        declarePass(frame, terms, all, 0);
        return;
    }
    uint32_t index = 0;
    for (const Variant term : {kEdges, kGlow, kGrade})
        if (all & term) declarePass(frame, terms, term, index++);
}

void CompositePass::declarePass(FrameState& frame, const CompositeTerms& terms, Variant variant, uint32_t index) {
    const VkPipeline chosen = pipeline(variant).get();
    const std::string name = index == 0 ? "post" : "post " + std::to_string(index + 1);
    graph::PassBuilder pass = frame.graph.addPass(name, graph::PassKind::Graphics);
    const graph::ImageRef source = frame.color, depth = frame.depth;
    const bool rawTaps = (variant & kEdges) && tier_ != tiers::Tier::PS11;
    const bool depthTaps = (variant & kEdges) && tier_ == tiers::Tier::PS30;
    const std::optional<graph::ImageRef> glow = variant & kGlow ? terms.glow : std::nullopt;
    const std::optional<CompositeTerms::Grade> grade = variant & kGrade ? terms.grade : std::nullopt;
    pass.sample(source);
    if (depthTaps) pass.sample(depth);
    if (glow) pass.sample(*glow);
    frame.color = pass.color(frame.graph.createImage(name + " colour", frame.sceneImage(colorFormat_)), graph::Load::Discard);
    frame.stats.postPasses++;
    pass.record([this, chosen, source, depth, rawTaps, depthTaps, glow, grade, index](graph::PassContext& context) {
        const VkDescriptorImageInfo frameImage{nearest_.get(), context.view(source), context.layout(source)};
        std::array<VkDescriptorImageInfo, SW_COMPOSITE_BINDINGS> images;
        images.fill(frameImage); // what a variant does not read
        if (rawTaps) images[SW_COMPOSITE_BINDING_FRAME_RAW] = {nearest_.get(), context.rawView(source), context.layout(source)};
        if (depthTaps) images[SW_COMPOSITE_BINDING_DEPTH] = {nearest_.get(), context.view(depth), context.layout(depth)};
        if (glow) images[SW_COMPOSITE_BINDING_GLOW] = {linear_.get(), context.rawView(*glow), context.layout(*glow)};
        if (grade && grade->table)
            images[SW_COMPOSITE_BINDING_LUT] = {linear_.get(), grade->table, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
        const uint32_t slot = context.frameSlot() * kMostPasses + index;
        const VkDescriptorSet set = set_.images(context_.device(), slot, images);
        gpu::CompositePush push{};
        push.texel = {1.0f / static_cast<float>(context.area().width), 1.0f / static_cast<float>(context.area().height), 0.0f,
                      0.0f};
        push.edges = {kEdgeStrengths.colour, kEdgeStrengths.depth, 0.0f, kEdgeStrengths.colourThreshold * kEdgeStrengths.colour};
        push.glow = {kGlowSettings.strength, 0.0f, 0.0f, 0.0f};
        if (grade) {
            push.lutScaleOffset = grade->lutScaleOffset;
            push.curve0 = grade->curves[0];
            push.curve1 = grade->curves[1];
            push.curve2 = grade->curves[2];
        }
        triangle_.draw(context.cmd(), chosen, set_.pipelineLayout.get(), set, std::as_bytes(std::span(&push, 1)));
    });
}

} // namespace sw::render
