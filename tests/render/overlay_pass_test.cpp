// The overlay pass on the device: quads land on exact pixels, opaque ones replace the
// scene, translucent ones blend in linear light, glyphs draw their texels, and pixels
// outside every quad keep the scene; with validation (synchronization included) on.
#include "context.hpp"
#include "tier_param.hpp"
#include "headless.hpp"
#include "overlay_font.hpp"
#include "frame_contributor.hpp"
#include "overlay_pass.hpp"
#include "shader_library.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace fs = std::filesystem;
using namespace sw::render;

namespace {

constexpr uint32_t kSize = 96;

struct Rendered {
    Rgba8Image plain, overlaid;
    int64_t overlayFragments = -1; // the overlay pass's, in its last frame
    bool countsFragments = false;  // the device has pipeline statistics
    int validationMessages = 0;
};

const uint8_t* pixel(const Rgba8Image& image, uint32_t x, uint32_t y) { return &image.pixels[(size_t{y} * image.width + x) * 4]; }

uint8_t toSrgb8(double linear) {
    const double encoded = linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
    return static_cast<uint8_t>(std::lround(std::clamp(encoded, 0.0, 1.0) * 255.0));
}
double fromSrgb8(uint8_t value) {
    const double c = value / 255.0;
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

Rendered render(sw::tiers::Tier tier, const OverlayList& list) {
    sw::vk::ContextOptions options;
    options.validation = true;
    sw::vk::Context context(options);
    ShaderLibrary shaders(context.device(), fs::path(SW_SOURCE_DIR) / "shaders", sw::shader::SpirvCache::defaultDirectory());
    const sw::scene::Scene scene = sw::scene::loadGltf((fs::path(SW_SHARED_DIR) / "assets" / "gltf-samples" / "Box.gltf").string());
    RenderSettings rendererOptions;
    rendererOptions.width = rendererOptions.height = kSize;
    rendererOptions.tier = tier;
    RenderWorld rendererWorld(scene);
    SceneRenderer renderer(context, shaders, rendererWorld, rendererOptions);
    Rendered out;
    out.plain = renderHeadless(context, renderer, 2).image;
    struct Overlay : FrameContributor {
        OverlayPass pass;
        const OverlayList& list;
        Overlay(sw::vk::Context& context, ShaderLibrary& shaders, const SceneRenderer& renderer, const OverlayList& quads)
            : pass(context, shaders, renderer.tier(), renderer.formats().color, VK_FORMAT_UNDEFINED, renderer.framesInFlight()),
              list(quads) {}
        void afterPost(FrameState& frame) override { pass.declare(frame, list); }
    } overlay(context, shaders, renderer, list);
    renderer.addContributor(&overlay);
    const HeadlessResult result = renderHeadless(context, renderer, 3);
    renderer.removeContributor(&overlay);
    out.overlaid = result.image;
    bool timed = false;
    for (const auto& time : result.passTimes)
        if (time.name == "overlay") {
            timed = true;
            out.overlayFragments = time.fragments;
        }
    out.countsFragments = context.device().supportsPipelineStatistics();
    EXPECT_TRUE(timed) << "the overlay pass has its own GPU timing";
    out.validationMessages = context.validationMessages();
    return out;
}

} // namespace

class OverlayPassTest : public ::testing::TestWithParam<sw::tiers::Tier> {};

TEST_P(OverlayPassTest, QuadsCoverExactlyTheirPixels) {
    OverlayList list;
    list.rect(8, 8, 16, 16, {1.0f, 0.0f, 0.0f, 1.0f});    // opaque red
    list.rect(40, 8, 16, 16, {0.0f, 0.0f, 1.0f, 0.5f});   // half blue
    list.text(8, 40, 4, "H", {0.0f, 1.0f, 0.0f, 1.0f});   // 4x4-pixel font texels
    const Rendered r = render(GetParam(), list);
    EXPECT_EQ(r.validationMessages, 0);

    for (uint32_t y = 8; y < 24; ++y)
        for (uint32_t x = 8; x < 24; ++x) {
            const uint8_t* p = pixel(r.overlaid, x, y);
            ASSERT_EQ(p[0], 255) << x << "," << y;
            ASSERT_EQ(p[1], 0);
            ASSERT_EQ(p[2], 0);
        }
    // Translucent: blended in linear light, written back as sRGB.
    for (uint32_t y = 9; y < 23; y += 4)
        for (uint32_t x = 41; x < 55; x += 4) {
            const uint8_t* scene = pixel(r.plain, x, y);
            const uint8_t* p = pixel(r.overlaid, x, y);
            EXPECT_NEAR(p[0], toSrgb8(fromSrgb8(scene[0]) * 0.5), 1);
            EXPECT_NEAR(p[2], toSrgb8(fromSrgb8(scene[2]) * 0.5 + 0.5), 1);
        }
    // The H: its left stem (font column 0) is lit, the gap between the stems (column 2
    // on row 0) shows the scene.
    for (uint32_t row = 0; row < 7; ++row) {
        const uint8_t* stem = pixel(r.overlaid, 8 + 1, 40 + row * 4 + 1);
        EXPECT_EQ(stem[1], 255) << "row " << row;
        EXPECT_EQ(stem[0], 0);
    }
    const uint8_t* gap = pixel(r.overlaid, 8 + 2 * 4 + 1, 40 + 1);
    const uint8_t* gapScene = pixel(r.plain, 8 + 2 * 4 + 1, 40 + 1);
    EXPECT_EQ(std::vector<uint8_t>(gap, gap + 3), std::vector<uint8_t>(gapScene, gapScene + 3));
    // Away from every quad the scene is untouched.
    for (uint32_t y = 0; y < kSize; y += 5)
        for (uint32_t x = 60; x < kSize; x += 5)
            ASSERT_EQ(std::vector<uint8_t>(pixel(r.overlaid, x, y), pixel(r.overlaid, x, y) + 4),
                      std::vector<uint8_t>(pixel(r.plain, x, y), pixel(r.plain, x, y) + 4))
                << x << "," << y;
}

// The GPU timer also counts each pass's fragments: two opaque 16x16 quads cover 512
// pixels, and only the overlay pass's are counted there. Vulkan lets a device count
// more invocations than covered pixels: lavapipe counts whole 4x4 blocks per triangle,
// so the four blocks each quad's diagonal crosses count twice (128 more).
TEST_P(OverlayPassTest, FragmentsShadedAreCountedPerPass) {
    OverlayList list;
    list.rect(8, 8, 16, 16, {1.0f, 0.0f, 0.0f, 1.0f});
    list.rect(40, 40, 16, 16, {0.0f, 1.0f, 0.0f, 1.0f});
    const Rendered r = render(GetParam(), list);
    EXPECT_EQ(r.validationMessages, 0);
    if (!r.countsFragments) GTEST_SKIP() << "the device has no pipeline statistics queries";
    EXPECT_GE(r.overlayFragments, 2 * 16 * 16);
    EXPECT_LE(r.overlayFragments, 2 * 16 * 16 + 2 * 4 * 16);
}

INSTANTIATE_TEST_SUITE_P(Tiers, OverlayPassTest,
                         ::testing::ValuesIn(sw::tiers::kAllTiers), sw::render::test::tierTestName);
