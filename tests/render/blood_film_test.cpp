// Blood on surfaces: the atlas a scene's receivers make (flow along each surface, boxes
// that map a world point to the atlas), and the blood film drawn at every tier from a
// field fed by spray (assets/scenes/blood_wall.gltf), against its goldens.
#include "blood_atlas.hpp"
#include "blood_runner.hpp"
#include "headless.hpp"
#include "image_compare.hpp"
#include "test_gpu.hpp"
#include "tier_param.hpp"

#include "fixed_point.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

namespace fs = std::filesystem;
using sw::render::BloodAtlas;

namespace {

const fs::path kBloodWall = fs::path(SW_SOURCE_DIR) / "assets" / "scenes" / "blood_wall.gltf";
const fs::path kBurst = fs::path(SW_SOURCE_DIR) / "assets" / "effects" / "blood_burst.json";

glm::vec2 flowAt(const BloodAtlas& atlas, uint32_t x, uint32_t y) {
    const size_t i = size_t{y} * atlas.surface.width + x;
    return {atlas.surface.normals[2 * i], atlas.surface.normals[2 * i + 1]};
}

TEST(BloodAtlas, TheWallRunsDownTheAtlasAndTheFloorHoldsStill) {
    const auto scene = sw::scene::loadGltf(kBloodWall.string());
    ASSERT_TRUE(sw::render::hasBloodReceivers(scene));
    const BloodAtlas atlas = sw::render::buildBloodAtlas(scene, 256, 256);
    EXPECT_EQ(atlas.coveredTexels, 256u * 256u) << "the wall and the floor strip tile the whole atlas";
    ASSERT_EQ(atlas.boxes.size(), 2u);
    // Averaged over a row, the normal map's slopes cancel and gravity remains: +v (down
    // the wall) at full strength on the wall, nothing on the floor.
    glm::vec2 wall(0.0f), floor(0.0f);
    for (uint32_t x = 0; x < 256; ++x) {
        wall += flowAt(atlas, x, 100) / 256.0f;
        floor += flowAt(atlas, x, 230) / 256.0f;
    }
    EXPECT_NEAR(wall.y, sw::render::kBloodFlowStrengths.gravity, 0.1f);
    EXPECT_NEAR(wall.x, 0.0f, 0.1f);
    EXPECT_NEAR(floor.y, 0.0f, 0.1f);
    EXPECT_NEAR(floor.x, 0.0f, 0.1f);
    // The normal map steers it: somewhere on the wall the flow bends sideways.
    float sideways = 0.0f;
    for (uint32_t x = 0; x < 256; ++x) sideways = std::max(sideways, std::abs(flowAt(atlas, x, 100).x));
    EXPECT_GT(sideways, 0.2f);
}

TEST(BloodAtlas, AReceiverBoxMapsAWorldPointToTheAtlasUvItIsDrawnAt) {
    const auto scene = sw::scene::loadGltf(kBloodWall.string());
    const BloodAtlas atlas = sw::render::buildBloodAtlas(scene, 256, 256);
    const auto& wall = atlas.boxes[0];
    const glm::vec3 p(1.0f, 1.5f, 0.0f); // 3 m of 4 along the wall's width, halfway down
    const float u = p.x * wall.uAxisX + p.y * wall.uAxisY + p.z * wall.uAxisZ + wall.uOffset;
    const float v = p.x * wall.vAxisX + p.y * wall.vAxisY + p.z * wall.vAxisZ + wall.vOffset;
    EXPECT_NEAR(u, 0.75f, 1e-5f);
    EXPECT_NEAR(v, 1.5f / 4.0f, 1e-5f);
    EXPECT_LE(wall.minZ, -0.01f + 1e-6f) << "thickened so spray cannot pass through the plane";
    EXPECT_GE(wall.maxZ, 0.01f - 1e-6f);
}

TEST(BloodAtlas, AReceiverWhoseAtlasUvLeavesTheAtlasIsRefusedByName) {
    auto scene = sw::scene::loadGltf(kBloodWall.string());
    scene.meshes[static_cast<size_t>(scene.nodes[0].mesh)].primitives[0].vertices[3].atlasUv.x = 1.5f;
    try {
        (void)sw::render::buildBloodAtlas(scene, 64, 64);
        FAIL() << "expected an error";
    } catch (const std::runtime_error& error) {
        EXPECT_NE(std::string(error.what()).find("node 'wall' primitive 0"), std::string::npos) << error.what();
        EXPECT_NE(std::string(error.what()).find("TEXCOORD_1"), std::string::npos) << error.what();
    }
}

TEST(BloodRunner, ASceneWithoutReceiversIsRefused) {
    const auto scene = sw::scene::loadGltf((fs::path(SW_SOURCE_DIR) / "assets" / "scenes" / "courtyard.gltf").string());
    sw::render::test::TestGpu gpu;
    sw::render::RenderSettings options;
    options.width = 64;
    options.height = 64;
    sw::render::RenderWorld rendererWorld(scene);
    sw::render::SceneRenderer renderer(gpu.context, gpu.shaders, rendererWorld, options);
    EXPECT_THROW(sw::render::BloodRunner(gpu.context, gpu.shaders, renderer, scene, kBurst, 1.0 / 60), std::runtime_error);
}

TEST(BloodFilmRegion, OnlyReceiversInTheRegionGetTheFilm) {
    const auto scene = sw::scene::loadGltf(kBloodWall.string());
    sw::render::test::TestGpu gpu;
    sw::render::RenderSettings options;
    options.width = 96;
    options.height = 64;
    sw::render::RenderWorld rendererWorld(scene);
    sw::render::SceneRenderer renderer(gpu.context, gpu.shaders, rendererWorld, options);
    sw::render::BloodRunner blood(gpu.context, gpu.shaders, renderer, scene, kBurst, 1.0 / 60);
    EXPECT_EQ(sw::render::renderHeadless(gpu.context, renderer, 1).statistics.bloodFilmDraws, 4u) << "no region: every receiver";
    blood.setRegions({{{-1.0f, 2.0f, -0.5f}, {1.0f, 2.5f, 0.5f}}}); // on the wall, above the floor strip
    EXPECT_EQ(sw::render::renderHeadless(gpu.context, renderer, 1).statistics.bloodFilmDraws, 2u) << "the wall only";
    blood.setRegions({{{-1.0f, 2.0f, -0.5f}, {1.0f, 2.5f, 0.5f}}, {{-1.0f, -0.2f, 0.5f}, {1.0f, 0.2f, 0.9f}}});
    EXPECT_EQ(sw::render::renderHeadless(gpu.context, renderer, 1).statistics.bloodFilmDraws, 4u) << "two regions: both";
    blood.setRegions({{{20.0f, 20.0f, 20.0f}, {21.0f, 21.0f, 21.0f}}});
    EXPECT_EQ(sw::render::renderHeadless(gpu.context, renderer, 1).statistics.bloodFilmDraws, 0u) << "nowhere near";
    blood.setRegions({});
    EXPECT_EQ(sw::render::renderHeadless(gpu.context, renderer, 1).statistics.bloodFilmDraws, 0u) << "no region: no film";
    EXPECT_EQ(gpu.context.validationMessages(), 0);
}

class BloodFilmRender : public ::testing::TestWithParam<sw::tiers::Tier> {};

// 150 frames of spray at 60 Hz: drops land, run down and start to dry; the film is
// deterministic (fixed-point field, order-free deposits), so the image is the golden's.
TEST_P(BloodFilmRender, EachTierDrawsTheFieldAndMatchesItsGolden) {
    const auto scene = sw::scene::loadGltf(kBloodWall.string());
    sw::render::test::TestGpu gpu;
    sw::render::RenderSettings options;
    options.width = 320;
    options.height = 240;
    options.tier = GetParam();
    {
        sw::render::RenderWorld plainWorld(scene);
        sw::render::SceneRenderer plain(gpu.context, gpu.shaders, plainWorld, options);
        EXPECT_EQ(sw::render::renderHeadless(gpu.context, plain, 2).statistics.bloodFilmDraws, 0u)
            << "without a field the receivers are drawn once, as any surface";
    }
    sw::render::RenderWorld rendererWorld(scene);
    sw::render::SceneRenderer renderer(gpu.context, gpu.shaders, rendererWorld, options);
    sw::render::BloodRunner blood(gpu.context, gpu.shaders, renderer, scene, kBurst, 1.0 / 60);
    const auto result = sw::render::renderHeadless(gpu.context, renderer, 150);
    EXPECT_EQ(gpu.context.validationMessages(), 0);
    const uint32_t passes = GetParam() == sw::tiers::Tier::PS11 ? 1u : 2u; // the stain, and the gloss above ps1.1
    EXPECT_EQ(result.statistics.bloodFilmDraws, 2u * passes);
    const sw::sims::BloodTotals totals = blood.field().totals();
    EXPECT_GT(totals.wet, 1.0) << "spray landed on the wall";
    EXPECT_GT(totals.stain, 0.0) << "and began to dry";
    EXPECT_TRUE(sw::render::test::matchesTierGolden(result.image, "blood_wall", GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Tiers, BloodFilmRender, ::testing::ValuesIn(sw::tiers::kAllTiers), sw::render::test::tierTestName);

} // namespace
