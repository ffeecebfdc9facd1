// ps1.1's two lightings on the courtyard (a sun, a point lamp, normal-mapped walls): one
// pass lights every surface once and still adds the lamp (per pixel, from its volume); the multipass lighting adds the
// highlight and the lamp in passes of its own. Both without a validation message.
#include "headless.hpp"
#include "lit_pass.hpp"
#include "test_gpu.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace fs = std::filesystem;
using sw::render::Ps11Lighting;

namespace {

struct Rendered {
    sw::render::FrameStatistics statistics;
    sw::render::Rgba8Image image;
};

Rendered renderCourtyard(Ps11Lighting lighting, bool lampOn = true) {
    const sw::scene::Scene scene = sw::scene::loadGltf((fs::path(SW_SOURCE_DIR) / "assets/scenes/courtyard.gltf").string());
    sw::render::test::TestGpu gpu;
    sw::render::RenderSettings options;
    options.width = 160;
    options.height = 120;
    options.tier = sw::tiers::Tier::PS11;
    options.ps11Lighting = lighting;
    sw::render::RenderWorld world(scene);
    for (size_t node = 0; node < scene.nodes.size(); ++node) {
        const int light = scene.nodes[node].light;
        if (light >= 0 && scene.lights[static_cast<size_t>(light)].type == sw::scene::LightType::Point)
            world.setVisible(static_cast<int>(node), lampOn);
    }
    sw::render::SceneRenderer renderer(gpu.context, gpu.shaders, world, options);
    const auto result = sw::render::renderHeadless(gpu.context, renderer, 2);
    EXPECT_EQ(gpu.context.validationMessages(), 0);
    return {result.statistics, result.image};
}

// The summed brightness of the image, as a measure of the light it received.
double brightness(const sw::render::Rgba8Image& image) {
    double sum = 0.0;
    for (size_t i = 0; i < image.pixels.size(); i += 4) sum += image.pixels[i] + image.pixels[i + 1] + image.pixels[i + 2];
    return sum;
}

TEST(Ps11Lighting, OnePassDrawsEachSurfaceOnceAndMultipassAddsItsPasses) {
    const Rendered single = renderCourtyard(Ps11Lighting::SinglePass);
    const Rendered multipass = renderCourtyard(Ps11Lighting::Multipass);
    EXPECT_EQ(single.statistics.lightPasses, 0u);
    EXPECT_GT(multipass.statistics.lightPasses, 0u) << "the lamp is in view: the multipass lighting gives it a pass";
    // The same visible draws, once each in one pass; again for the highlight and the lamp in several.
    EXPECT_GT(multipass.statistics.drawsSubmitted, single.statistics.drawsSubmitted);
}

TEST(Ps11Lighting, OnePassStillAddsThePointLight) {
    // If the lamp were still counted as lit in a pass of its own, one pass would drop it.
    const double lit = brightness(renderCourtyard(Ps11Lighting::SinglePass, true).image);
    const double dark = brightness(renderCourtyard(Ps11Lighting::SinglePass, false).image);
    EXPECT_GT(lit, dark * 1.02) << "the lamp adds light in one pass too";
}

TEST(Ps11Lighting, OnlyTheMultipassLightingLeavesLightsToPasses) {
    sw::gpu::LightUniforms lights{};
    lights.lightCount.x = 3.0f;
    sw::render::LitPass(sw::tiers::Tier::PS11, Ps11Lighting::Multipass).prepareLights(lights);
    EXPECT_EQ(lights.lightCount.y, 1.0f) << "the nearest gets a pass";
    sw::render::LitPass(sw::tiers::Tier::PS11, Ps11Lighting::SinglePass).prepareLights(lights);
    EXPECT_EQ(lights.lightCount.y, 0.0f);
    // The other tiers light in one pass whatever the ps1.1 setting.
    sw::render::LitPass(sw::tiers::Tier::PS20, Ps11Lighting::Multipass).prepareLights(lights);
    EXPECT_EQ(lights.lightCount.y, 0.0f);
}

} // namespace
