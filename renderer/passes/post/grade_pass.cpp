#include "grade_pass.hpp"

#include "half_float.hpp"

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

GradePass::GradePass(const PostEffectSetup& setup) {
    const CubeLut lut = loadCubeLut(setup.argument);
    if (usesTable(setup.tier)) {
        table_ = createTable(setup.context, lut);
        term_.table = table_.view();
    }
    const float n = static_cast<float>(kGradeSettings.textureSize);
    term_.lutScaleOffset = glm::vec4((n - 1.0f) / n, 0.5f / n, 0.0f, 0.0f);
    const GradeCurves curves = fitGradeCurves(lut);
    for (size_t p = 0; p < 3; ++p) term_.curves[p] = glm::vec4(curves.points[p][0], curves.points[p][1], curves.points[p][2], 0.0f);
}

void GradePass::declare(FrameState&, CompositeTerms& terms) { terms.grade = term_; }

} // namespace sw::render
