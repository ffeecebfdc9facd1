#include "grade_pass.hpp"

#include "half_float.hpp"
#include "post_contracts.h"
#include "sampler.hpp"

#include <cmath>
#include <vector>

namespace sw::render {
namespace {

float encodeSrgb(float linear) {
    linear = std::clamp(linear, 0.0f, 1.0f);
    return linear <= 0.0031308f ? linear * 12.92f : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

float decodeSrgb(float encoded) {
    return encoded <= 0.04045f ? encoded / 12.92f : std::pow((std::max(encoded, 0.0f) + 0.055f) / 1.055f, 2.4f);
}

bool usesTable(tiers::Tier tier) { return tier != tiers::Tier::PS11; }

vk::GpuImage createTable(vk::Context& context, const CubeLut& lut) {
    const auto& device = context.device();
    const VkFormat format = VK_FORMAT_R16G16B16A16_SFLOAT;
    const VkFormatFeatureFlags needs = VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT |
                                       VK_FORMAT_FEATURE_TRANSFER_DST_BIT;
    if (!device.supportsFormat(format, needs))
        throw std::runtime_error(std::string(device.properties().deviceName) +
                                 ": R16G16B16A16_SFLOAT 3D textures cannot be filtered (the colour grade needs them)");
    const uint32_t n = kGradeSettings.textureSize;
    std::vector<uint16_t> texels;
    texels.reserve(size_t{n} * n * n * 4);
    for (uint32_t b = 0; b < n; ++b)
        for (uint32_t g = 0; g < n; ++g)
            for (uint32_t r = 0; r < n; ++r) {
                const auto linear = [&](uint32_t i) {
                    const float u = static_cast<float>(i) / static_cast<float>(n - 1);
                    return u * u;
                };
                const Rgb out = gradedLinear(lut, {linear(r), linear(g), linear(b)});
                for (float c : out) texels.push_back(sims::floatToHalf(c));
                texels.push_back(sims::floatToHalf(1.0f));
            }
    vk::ImageDesc desc;
    desc.format = format;
    desc.width = desc.height = desc.depth = n;
    desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    vk::GpuImage image(device, context.allocator(), desc, "colour grade table");
    const std::span<const std::byte> level = std::as_bytes(std::span<const uint16_t>(texels));
    context.uploader().toImage(image, std::span<const std::span<const std::byte>>(&level, 1));
    context.uploader().flush();
    return image;
}

} // namespace

Rgb gradedLinear(const CubeLut& lut, const Rgb& linear) {
    // The table maps display-encoded colour (its domain the input range) to display-encoded colour.
    Rgb out = lut.sample({encodeSrgb(linear[0]), encodeSrgb(linear[1]), encodeSrgb(linear[2])});
    for (float& c : out) c = decodeSrgb(c);
    return out;
}

GradeCurves fitGradeCurves(const CubeLut& lut) {
    // B(t) = (1-t)^2 P0 + 2t(1-t) P1 + t^2 P2, the least-squares fit of the grey axis: the
    // normal equations (the same 3x3 matrix for every channel), solved by Cramer's rule.
    std::array<std::array<double, 3>, 3> m{};
    std::array<std::array<double, 3>, 3> rhs{}; // [basis][channel]
    for (uint32_t i = 0; i < kGradeSettings.curveSamples; ++i) {
        const double t = static_cast<double>(i) / static_cast<double>(kGradeSettings.curveSamples - 1);
        const std::array<double, 3> basis{(1 - t) * (1 - t), 2 * t * (1 - t), t * t};
        const auto tf = static_cast<float>(t);
        const Rgb f = gradedLinear(lut, {tf, tf, tf});
        for (int a = 0; a < 3; ++a) {
            for (int b = 0; b < 3; ++b) m[a][b] += basis[a] * basis[b];
            for (int c = 0; c < 3; ++c) rhs[a][c] += basis[a] * static_cast<double>(f[c]);
        }
    }
    const auto det = [](const std::array<std::array<double, 3>, 3>& a) {
        return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
               a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    };
    const double whole = det(m);
    GradeCurves curves;
    for (int c = 0; c < 3; ++c)
        for (int p = 0; p < 3; ++p) {
            auto replaced = m;
            for (int row = 0; row < 3; ++row) replaced[row][p] = rhs[row][c];
            curves.points[p][c] = static_cast<float>(det(replaced) / whole);
        }
    return curves;
}

GradePass::GradePass(const PostEffectSetup& setup)
    : context_(setup.context), colorFormat_(setup.colorFormat), tier_(setup.tier),
      lut_(loadCubeLut(setup.argument)), curves_(fitGradeCurves(lut_)), triangle_(setup.context) {
    const auto& device = context_.device();
    sampler_ = vk::createClampedSampler(device, VK_FILTER_LINEAR, "colour grade sampler");
    if (usesTable(tier_)) table_ = createTable(context_, lut_);
    const VkDescriptorSetLayoutBinding bindings[] = {
        {SW_GRADE_BINDING_FRAME, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
        {SW_GRADE_BINDING_LUT, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}};
    const VkPushConstantRange range{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(gpu::GradePush)};
    set_ = vk::SingleSet(device, {bindings, usesTable(tier_) ? 2u : 1u}, range, "colour grade set", {}, setup.framesInFlight);
    pipeline_ = FullScreenTriangle::pipeline(
        context_, set_.pipelineLayout.get(),
        setup.shaders.get({"post_fullscreen.vert", shader::Stage::Vertex, {}, tier_}).module.get(),
        setup.shaders.get({"post_grade.frag", shader::Stage::Fragment, {}, tier_}).module.get(), colorFormat_,
        "colour grade");
}

void GradePass::declare(FrameState& frame) {
    graph::PassBuilder pass = frame.graph.addPass("grade", graph::PassKind::Graphics);
    const graph::ImageRef source = frame.color;
    pass.sample(source);
    frame.color = pass.color(frame.graph.createImage("graded colour", frame.sceneImage(colorFormat_)), graph::Load::Discard);
    frame.stats.postPasses++;
    pass.record([this, source](graph::PassContext& context) {
        std::vector<VkDescriptorImageInfo> images(usesTable(tier_) ? 2 : 1);
        images[SW_GRADE_BINDING_FRAME] = {sampler_.get(), context.view(source), context.layout(source)};
        if (usesTable(tier_))
            images[SW_GRADE_BINDING_LUT] = {sampler_.get(), table_.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
        const VkDescriptorSet set = set_.images(context_.device(), context.frameSlot(), images);
        const float n = static_cast<float>(kGradeSettings.textureSize);
        gpu::GradePush push{};
        push.lutScaleOffset = glm::vec4((n - 1.0f) / n, 0.5f / n, 0.0f, 0.0f);
        const auto point = [](const Rgb& p) { return glm::vec4(p[0], p[1], p[2], 0.0f); };
        push.curve0 = point(curves_.points[0]);
        push.curve1 = point(curves_.points[1]);
        push.curve2 = point(curves_.points[2]);
        triangle_.draw(context.cmd(), pipeline_.get(), set_.pipelineLayout.get(), set, std::as_bytes(std::span(&push, 1)));
    });
}

} // namespace sw::render
