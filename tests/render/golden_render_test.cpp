// Renders every sample model and our own scenes headless on the Vulkan device (lavapipe
// in CI) with the validation layer on, and compares each with its committed golden.
#include "context.hpp"
#include "headless.hpp"
#include "image_compare.hpp"
#include "shader_library.hpp"

#include <gtest/gtest.h>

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
            {"courtyard", scenes / "courtyard.gltf"}};
}

class GoldenRender : public ::testing::TestWithParam<Case> {};

TEST_P(GoldenRender, MatchesGoldenWithNoValidationMessages) {
    const Case& c = GetParam();
    const sw::scene::Scene scene = sw::scene::loadGltf(c.file.string());
    sw::vk::ContextOptions options;
    options.validation = true;
    sw::vk::Context context(options);
    sw::render::ShaderLibrary shaders(context.device(), fs::path(SW_SOURCE_DIR) / "shaders",
                                      sw::shader::SpirvCache::defaultDirectory());
    sw::render::RendererOptions rendererOptions;
    rendererOptions.width = 320;
    rendererOptions.height = 240;
    sw::render::SceneRenderer renderer(context, shaders, scene, rendererOptions);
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
