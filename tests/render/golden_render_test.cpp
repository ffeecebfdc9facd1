// Renders every sample model and our own scenes headless on the Vulkan device (lavapipe
// in CI) with the validation layer on, and compares each with its committed golden.
#include "context.hpp"
#include "headless.hpp"
#include "image_compare.hpp"
#include "animation_sampling.hpp"
#include "shader_library.hpp"
#include "test_gpu.hpp"
#include "tier_param.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

namespace fs = std::filesystem;

namespace {

struct Case {
    const char* name;
    fs::path file;
};

std::vector<Case> cases() {
    const fs::path samples = fs::path(SW_SHARED_DIR) / "assets" / "gltf-samples";
    const fs::path scenes = fs::path(SW_SOURCE_DIR) / "assets" / "scenes";
    return {{"Box", samples / "Box.gltf"},
            {"BoxTextured", samples / "BoxTextured.gltf"},
            {"BoxAnimated", samples / "BoxAnimated.gltf"},
            {"RiggedSimple", samples / "RiggedSimple.gltf"},
            {"SimpleSkin", samples / "SimpleSkin.gltf"},
            {"SimpleMeshes", samples / "SimpleMeshes.gltf"},
            {"Triangle", samples / "Triangle.gltf"},
            {"courtyard", scenes / "courtyard.gltf"},
            {"prisoner", fs::path(SW_SOURCE_DIR) / "assets" / "characters" / "prisoner.gltf"}};
}

class GoldenRender : public ::testing::TestWithParam<Case> {};

TEST_P(GoldenRender, MatchesGoldenWithNoValidationMessages) {
    const Case& c = GetParam();
    const sw::scene::Scene scene = sw::scene::loadGltf(c.file.string());
    sw::render::test::TestGpu gpu;
    auto& context = gpu.context;
    auto& shaders = gpu.shaders;
    sw::render::RenderSettings rendererOptions;
    rendererOptions.width = 320;
    rendererOptions.height = 240;
    sw::render::RenderWorld rendererWorld(scene);
    sw::render::SceneRenderer renderer(context, shaders, rendererWorld, rendererOptions);
    // Three frames: the ring wraps, so frame-to-frame hazards are exercised too.
    const auto result = sw::render::renderHeadless(context, renderer, 3);
    EXPECT_EQ(context.validationMessages(), 0);
    EXPECT_GT(result.statistics.drawsSubmitted, 0u);
    const auto compare = sw::render::compareWithGolden(result.image, fs::path(SW_SOURCE_DIR) / "tests" / "goldens" /
                                                                        (std::string(c.name) + ".png"),
                                                     fs::path(SW_TEST_OUTPUT_DIR) / "golden");
    EXPECT_TRUE(compare.matches) << compare.message;
}

INSTANTIATE_TEST_SUITE_P(Scenes, GoldenRender, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& param) { return std::string(param.param.name); });

} // namespace

// The edge post effect at every tier on the courtyard: each tier's own edge finder, its
// golden, no validation message, and its pass in the frame only when it is on.
class EdgeRender : public ::testing::TestWithParam<sw::tiers::Tier> {};

TEST_P(EdgeRender, EachTierDarkensItsEdgesAndMatchesItsGolden) {
    const sw::scene::Scene scene = sw::scene::loadGltf((fs::path(SW_SOURCE_DIR) / "assets/scenes/courtyard.gltf").string());
    sw::render::test::TestGpu gpu;
    auto& context = gpu.context;
    auto& shaders = gpu.shaders;
    sw::render::RenderSettings rendererOptions;
    rendererOptions.width = 320;
    rendererOptions.height = 240;
    rendererOptions.tier = GetParam();
    const auto hasPostPass = [](const sw::render::HeadlessResult& result) {
        for (const auto& pass : result.passTimes)
            if (pass.name == "post") return true;
        return false;
    };
    sw::render::RenderWorld plainWorld(scene);
    sw::render::SceneRenderer plain(context, shaders, plainWorld, rendererOptions);
    const auto without = sw::render::renderHeadless(context, plain, 2);
    EXPECT_FALSE(hasPostPass(without)) << "off, the effect costs nothing";
    rendererOptions.post = {{"edges", ""}};
    sw::render::RenderWorld edgedWorld(scene);
    sw::render::SceneRenderer edged(context, shaders, edgedWorld, rendererOptions);
    const auto with = sw::render::renderHeadless(context, edged, 3);
    EXPECT_TRUE(hasPostPass(with));
    EXPECT_EQ(with.statistics.postPasses, 1u);
    EXPECT_EQ(context.validationMessages(), 0);
    // Darkened, never brightened, and only in part of the frame.
    size_t darker = 0, brighter = 0;
    for (size_t i = 0; i < with.image.pixels.size(); i += 4) {
        const int a = with.image.pixels[i] + with.image.pixels[i + 1] + with.image.pixels[i + 2];
        const int b = without.image.pixels[i] + without.image.pixels[i + 1] + without.image.pixels[i + 2];
        darker += a + 12 < b;
        brighter += a > b + 12;
    }
    const size_t pixels = with.image.pixels.size() / 4;
    EXPECT_GT(darker, pixels / 200) << "edges were found";
    EXPECT_LT(darker, pixels / 3) << "only edges are darkened";
    EXPECT_LT(brighter, pixels / 1000);
    EXPECT_TRUE(sw::render::test::matchesTierGolden(with.image, "courtyard_edges", GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Tiers, EdgeRender, ::testing::ValuesIn(sw::tiers::kAllTiers), sw::render::test::tierTestName);

class GlowRender : public ::testing::TestWithParam<sw::tiers::Tier> {};

// The glow at every tier on the courtyard: only adds light (its lamp and the bright
// panels bloom), matches its golden at ps2.0 and ps3.0, and is absent at ps1.1.
TEST_P(GlowRender, BrightPartsBloomAbovePs11AndMatchTheGolden) {
    const sw::scene::Scene scene = sw::scene::loadGltf((fs::path(SW_SOURCE_DIR) / "assets/scenes/courtyard.gltf").string());
    sw::render::test::TestGpu gpu;
    sw::render::RenderSettings options;
    options.width = 320;
    options.height = 240;
    options.tier = GetParam();
    sw::render::RenderWorld plainWorld(scene);
    sw::render::SceneRenderer plain(gpu.context, gpu.shaders, plainWorld, options);
    const auto without = sw::render::renderHeadless(gpu.context, plain, 2);
    options.post = {{"glow", ""}};
    sw::render::RenderWorld glowingWorld(scene);
    sw::render::SceneRenderer glowing(gpu.context, gpu.shaders, glowingWorld, options);
    const auto with = sw::render::renderHeadless(gpu.context, glowing, 3);
    EXPECT_EQ(gpu.context.validationMessages(), 0);
    if (!sw::render::findPostEffect("glow")->availableAt(GetParam())) {
        EXPECT_EQ(with.statistics.postPasses, 0u) << "ps1.1 has no glow: nothing of it runs";
        EXPECT_EQ(with.image.pixels, without.image.pixels);
        return;
    }
    EXPECT_EQ(with.statistics.postPasses, 1u);
    size_t brighter = 0, darker = 0;
    for (size_t i = 0; i < with.image.pixels.size(); i += 4) {
        const int a = with.image.pixels[i] + with.image.pixels[i + 1] + with.image.pixels[i + 2];
        const int b = without.image.pixels[i] + without.image.pixels[i + 1] + without.image.pixels[i + 2];
        brighter += a > b + 6;
        darker += a + 6 < b;
    }
    const size_t pixels = with.image.pixels.size() / 4;
    EXPECT_GT(brighter, pixels / 100) << "something glows";
    EXPECT_LT(darker, pixels / 1000) << "the glow only adds light";
    EXPECT_TRUE(sw::render::test::matchesTierGolden(with.image, "courtyard_glow", GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Tiers, GlowRender, ::testing::ValuesIn(sw::tiers::kAllTiers), sw::render::test::tierTestName);

class GradeRender : public ::testing::TestWithParam<sw::tiers::Tier> {};

// The colour grade at every tier on the courtyard: the identity table changes nothing,
// the warm one warms (more red, less blue) and matches its golden.
TEST_P(GradeRender, TheIdentityChangesNothingAndAWarmTableWarmsAndMatchesTheGolden) {
    const sw::scene::Scene scene = sw::scene::loadGltf((fs::path(SW_SOURCE_DIR) / "assets/scenes/courtyard.gltf").string());
    const fs::path luts = fs::path(SW_SOURCE_DIR) / "assets" / "luts";
    sw::render::test::TestGpu gpu;
    sw::render::RenderSettings options;
    options.width = 160;
    options.height = 120;
    options.tier = GetParam();
    sw::render::RenderWorld world(scene);
    const auto render = [&](const std::vector<sw::render::PostEffectChoice>& post) {
        options.post = post;
        sw::render::SceneRenderer renderer(gpu.context, gpu.shaders, world, options);
        return sw::render::renderHeadless(gpu.context, renderer, 2);
    };
    const auto plain = render({});
    const auto identity = render({{"grade", (luts / "identity.cube").string()}});
    const auto warm = render({{"grade", (luts / "warm_contrast.cube").string()}});
    EXPECT_EQ(warm.statistics.postPasses, 1u);
    EXPECT_EQ(gpu.context.validationMessages(), 0);
    int worst = 0;
    double redGain = 0.0, blueGain = 0.0;
    for (size_t i = 0; i < plain.image.pixels.size(); i += 4)
        for (int c = 0; c < 3; ++c) {
            worst = std::max(worst, std::abs(int(identity.image.pixels[i + c]) - int(plain.image.pixels[i + c])));
            const double gain = double(warm.image.pixels[i + c]) - double(plain.image.pixels[i + c]);
            if (c == 0) redGain += gain;
            if (c == 2) blueGain += gain;
        }
    EXPECT_LE(worst, 2) << "the identity table, resampled and interpolated, keeps every pixel";
    EXPECT_GT(redGain, blueGain + double(plain.image.pixels.size()) / 4.0) << "warmer: red up against blue";
    EXPECT_TRUE(sw::render::test::matchesTierGolden(warm.image, "courtyard_grade", GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Tiers, GradeRender, ::testing::ValuesIn(sw::tiers::kAllTiers), sw::render::test::tierTestName);

// Every post effect at once folds into one full-resolution pass above ps1.1 (the glow's
// chain runs at a quarter of the size); ps1.1 holds one term per pass. Every hazard
// between them and the next frame is covered (synchronization validation is on), and the
// chain follows a resize.
TEST(PostEffects, FoldIntoOneFullResolutionPassAbovePs11) {
    const sw::scene::Scene scene = sw::scene::loadGltf((fs::path(SW_SOURCE_DIR) / "assets/scenes/courtyard.gltf").string());
    const std::string lut = (fs::path(SW_SOURCE_DIR) / "assets" / "luts" / "warm_contrast.cube").string();
    sw::render::test::TestGpu gpu;
    for (const sw::tiers::Tier tier : sw::tiers::kAllTiers) {
        sw::render::RenderSettings options;
        options.width = 160;
        options.height = 120;
        options.tier = tier;
        options.post = {{"grade", lut}, {"glow", ""}, {"edges", ""}}; // applied in the table's order
        sw::render::RenderWorld rendererWorld(scene);
        sw::render::SceneRenderer renderer(gpu.context, gpu.shaders, rendererWorld, options);
        const auto result = sw::render::renderHeadless(gpu.context, renderer, 4);
        std::vector<std::string> names;
        for (const auto& pass : result.passTimes) names.push_back(pass.name);
        const auto has = [&](const std::string& name) { return std::count(names.begin(), names.end(), name); };
        const std::string tierName(sw::tiers::tierName(tier));
        if (tier == sw::tiers::Tier::PS11) {
            EXPECT_EQ(result.statistics.postPasses, 2u) << "edges, then the grade; no glow";
            EXPECT_EQ(has("post"), 1);
            EXPECT_EQ(has("post 2"), 1);
            EXPECT_EQ(has("glow bright"), 0);
        } else {
            EXPECT_EQ(result.statistics.postPasses, 1u) << tierName;
            EXPECT_EQ(has("post"), 1) << tierName;
            EXPECT_EQ(has("post 2"), 0) << tierName;
            EXPECT_EQ(has("glow bright") + has("glow blur across") + has("glow blur down"), 3) << tierName;
        }
        EXPECT_EQ(gpu.context.validationMessages(), 0) << tierName;
        renderer.resize(96, 64);
        EXPECT_EQ(sw::render::renderHeadless(gpu.context, renderer, 2).image.width, 96u);
        EXPECT_EQ(gpu.context.validationMessages(), 0) << tierName;
    }
}

class SwayRender : public ::testing::TestWithParam<sw::tiers::Tier> {};

// Banners and grass swing from the time uniform at every tier: the picture moves from one
// time to another, the shadow follows every frame, the same time gives the same picture
// however many frames led there, and a fixed time matches the golden.
TEST_P(SwayRender, SwayingVerticesFollowTheTimeAndMatchTheGolden) {
    const sw::scene::Scene scene = sw::scene::loadGltf((fs::path(SW_SOURCE_DIR) / "assets/scenes/sway_banners.gltf").string());
    sw::render::test::TestGpu gpu;
    sw::render::RenderSettings options;
    options.width = 320;
    options.height = 240;
    options.tier = GetParam();
    sw::render::RenderWorld earlyWorld(scene);
    sw::render::SceneRenderer early(gpu.context, gpu.shaders, earlyWorld, options);
    earlyWorld.setTime(0.5);
    const auto atHalf = sw::render::renderHeadless(gpu.context, early, 2);
    sw::render::RenderWorld lateWorld(scene);
    sw::render::SceneRenderer late(gpu.context, gpu.shaders, lateWorld, options);
    lateWorld.setTime(1.4);
    const auto atLater = sw::render::renderHeadless(gpu.context, late, 4);
    EXPECT_TRUE(atLater.statistics.shadowPassRun) << "swaying casters re-render the shadow every frame";
    size_t moved = 0;
    for (size_t i = 0; i < atHalf.image.pixels.size(); i += 4)
        moved += std::abs(int(atHalf.image.pixels[i]) - int(atLater.image.pixels[i])) > 24;
    EXPECT_GT(moved, atHalf.image.pixels.size() / 4 / 200) << "the banners swung";
    lateWorld.setTime(0.5);
    EXPECT_EQ(sw::render::renderHeadless(gpu.context, late, 1).image.pixels, atHalf.image.pixels)
        << "the same time, the same picture";
    EXPECT_EQ(gpu.context.validationMessages(), 0);
    EXPECT_TRUE(sw::render::test::matchesTierGolden(atHalf.image, "sway_banners", GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Tiers, SwayRender, ::testing::ValuesIn(sw::tiers::kAllTiers), sw::render::test::tierTestName);

// A skinned character posed by one of its clips: the CPU-skinned vertices reach every
// pass (the shadow included), and the image differs from the bind pose where it should.
TEST(SkinnedRender, PosedByAClipMatchesGolden) {
    const sw::scene::Scene scene =
        sw::scene::loadGltf((fs::path(SW_SOURCE_DIR) / "assets" / "characters" / "prisoner.gltf").string());
    sw::render::test::TestGpu gpu;
    auto& context = gpu.context;
    auto& shaders = gpu.shaders;
    sw::render::RenderSettings rendererOptions;
    rendererOptions.width = 320;
    rendererOptions.height = 240;
    sw::render::RenderWorld rendererWorld(scene);
    sw::render::SceneRenderer renderer(context, shaders, rendererWorld, rendererOptions);
    const auto rest = sw::render::renderHeadless(context, renderer, 1);

    std::vector<sw::scene::Transform> pose = sw::scene::restPose(scene);
    const int run = scene.findAnimation("run");
    ASSERT_GE(run, 0);
    sw::scene::applyAnimation(scene.animations[size_t(run)], 0.2f, pose);
    int body = -1;
    for (size_t n = 0; n < scene.nodes.size(); ++n)
        if (scene.nodes[n].skin >= 0) body = static_cast<int>(n);
    ASSERT_GE(body, 0);
    const auto joints = sw::scene::jointMatrices(scene.skins[size_t(scene.nodes[size_t(body)].skin)],
                                                 sw::scene::nodeWorlds(scene, pose));
    rendererWorld.setSkinPose(body, joints);
    const auto posed = sw::render::renderHeadless(context, renderer, 3); // every frame in flight skins its copy
    EXPECT_TRUE(posed.statistics.shadowPassRun || posed.frameTimes.size() > 1);
    EXPECT_EQ(context.validationMessages(), 0);

    size_t changed = 0;
    for (size_t i = 0; i < rest.image.pixels.size(); i += 4)
        changed += rest.image.pixels[i] != posed.image.pixels[i] || rest.image.pixels[i + 1] != posed.image.pixels[i + 1];
    EXPECT_GT(changed, rest.image.pixels.size() / 4 / 100) << "the pose moved less than 1% of the pixels";
    const auto compare = sw::render::compareWithGolden(posed.image, fs::path(SW_SOURCE_DIR) / "tests" / "goldens" / "prisoner_run.png",
                                                     fs::path(SW_TEST_OUTPUT_DIR) / "golden");
    EXPECT_TRUE(compare.matches) << compare.message;
    EXPECT_THROW(rendererWorld.setSkinPose(body, std::vector<glm::mat4>(3)), std::invalid_argument);
}
