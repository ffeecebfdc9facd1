// Variant keys: which features each stage sees, and that the renderer compiles only the
// variants a scene uses and refuses one that exceeds its tier.
#include "context.hpp"
#include "scene_renderer.hpp"
#include "shader_library.hpp"
#include "variant_key.hpp"

#include <gtest/gtest.h>

namespace fs = std::filesystem;
using namespace sw::render;
using sw::shader::Stage;
using sw::tiers::Tier;

namespace {

bool hasDefine(const std::vector<sw::shader::Define>& defines, const std::string& name) {
    for (const auto& define : defines)
        if (define.name == name) return true;
    return false;
}

TEST(VariantKey, VertexStageIgnoresFragmentOnlyFeatures) {
    const VariantKey key{Tier::PS30, kAlphaMask | kNormalMap};
    EXPECT_EQ(key.featuresFor(Stage::Vertex), uint32_t(kNormalMap));
    EXPECT_EQ(key.featuresFor(Stage::Fragment), uint32_t(kAlphaMask | kNormalMap));
    EXPECT_FALSE(hasDefine(key.defines(Stage::Vertex), "ALPHA_MASK"));
    EXPECT_TRUE(hasDefine(key.defines(Stage::Fragment), "ALPHA_MASK"));
}

TEST(VariantKey, SwayIsAVertexStageFeatureAtEveryTier) {
    for (Tier tier : {Tier::PS11, Tier::PS20, Tier::PS30}) {
        const VariantKey key{tier, kVertexSway | kBaseColorMap, 1};
        EXPECT_TRUE(hasDefine(key.defines(Stage::Vertex), "VERTEX_SWAY"));
        EXPECT_FALSE(hasDefine(key.defines(Stage::Fragment), "VERTEX_SWAY")) << "pixel shaders are shared with still draws";
        EXPECT_EQ(key.featuresFor(Stage::Fragment), uint32_t(kBaseColorMap));
    }
    EXPECT_EQ((VariantKey{Tier::PS30, kVertexSway}.litVertexAttributes()), 0xBu) << "the weight is TEXCOORD_0's v";
}

TEST(VariantKey, Ps11DropsTheEmissiveMapItHasNoRegistersFor) {
    const VariantKey key{Tier::PS11, kNormalMap | kBaseColorMap | kEmissiveMap};
    EXPECT_EQ(key.featuresFor(Stage::Fragment), uint32_t(kNormalMap | kBaseColorMap));
    EXPECT_FALSE(hasDefine(key.defines(Stage::Fragment), "HAS_EMISSIVE_MAP"));
    EXPECT_TRUE(hasDefine(key.defines(Stage::Fragment), "HAS_NORMAL_MAP")) << "ps1.1 bump-maps with dot3";
    EXPECT_EQ((VariantKey{Tier::PS11, kBaseColorMap}.litVertexAttributes()), 0xBu) << "position, normal, uv";
    EXPECT_EQ((VariantKey{Tier::PS20, kNormalMap}.litVertexAttributes()), 0xFu) << "and the tangent";
    EXPECT_EQ((VariantKey{Tier::PS30, 0}.litVertexAttributes()), 0x3u) << "no map: no uv";
}

TEST(VariantKey, OnlyPs11sLitVertexStageSeesItsMultipassLighting) {
    VariantKey key{Tier::PS11, kBaseColorMap};
    key.ps11Multipass = true;
    EXPECT_TRUE(hasDefine(key.defines(Stage::Vertex), "PS11_MULTIPASS"));
    EXPECT_FALSE(hasDefine(key.defines(Stage::Fragment), "PS11_MULTIPASS")) << "the lit pixel shader is the same";
    key.ps11Multipass = false;
    EXPECT_FALSE(hasDefine(key.defines(Stage::Vertex), "PS11_MULTIPASS"));
    VariantKey ramp{Tier::PS11, kRampShading};
    ramp.ps11Multipass = true;
    EXPECT_FALSE(hasDefine(ramp.defines(Stage::Vertex), "PS11_MULTIPASS")) << "the ramp lights with the sun alone";
    VariantKey above{Tier::PS20, kBaseColorMap, 1};
    above.ps11Multipass = true;
    EXPECT_FALSE(hasDefine(above.defines(Stage::Vertex), "PS11_MULTIPASS"));
}

TEST(VariantKey, MaterialFeaturesFollowTheMaterial) {
    const auto scene = sw::scene::loadGltf((fs::path(SW_SOURCE_DIR) / "assets/scenes/courtyard.gltf").string());
    std::set<uint32_t> seen;
    for (size_t m = 0; m < scene.materials.size(); ++m) {
        const uint32_t features = materialFeatures(scene, static_cast<int>(m));
        EXPECT_EQ(bool(features & kNormalMap), scene.materials[m].normalTexture >= 0) << scene.materials[m].name;
        EXPECT_EQ(bool(features & kBaseColorMap), scene.materials[m].baseColorTexture >= 0) << scene.materials[m].name;
        seen.insert(features);
    }
    EXPECT_EQ(materialFeatures(scene, -1), 0u);
    EXPECT_GE(seen.size(), 3u) << "the test scene should exercise several variants";
}

TEST(VariantKey, RampShadingDropsTheMapsItDoesNotRead) {
    const auto scene = sw::scene::loadGltf((fs::path(SW_SOURCE_DIR) / "assets/scenes/ramp_figures.gltf").string());
    size_t ramps = 0;
    for (size_t m = 0; m < scene.materials.size(); ++m) {
        if (scene.materials[m].shading != sw::scene::Shading::Ramp) continue;
        ++ramps;
        EXPECT_EQ(materialFeatures(scene, static_cast<int>(m)), uint32_t(kRampShading)) << scene.materials[m].name;
    }
    EXPECT_EQ(ramps, 3u);
    EXPECT_FALSE(hasDefine(VariantKey{Tier::PS30, kRampShading, 4}.defines(Stage::Fragment), "POINT_LIGHTS"))
        << "the ramp lights with the sun alone";
}

struct VariantCount {
    const char* file;
    size_t litVariants;
};

class CompiledVariants : public ::testing::TestWithParam<VariantCount> {};

TEST_P(CompiledVariants, OnlyTheVariantsTheSceneUses) {
    const fs::path file = GetParam().file[0] == '/' ? fs::path(GetParam().file) : fs::path(SW_SOURCE_DIR) / GetParam().file;
    const auto scene = sw::scene::loadGltf(file.string());
    sw::vk::ContextOptions options;
    options.validation = true;
    sw::vk::Context context(options);
    ShaderLibrary shaders(context.device(), fs::path(SW_SOURCE_DIR) / "shaders", sw::shader::SpirvCache::defaultDirectory());
    for (Tier tier : sw::tiers::kAllTiers) {
        RenderSettings rendererOptions;
        rendererOptions.width = rendererOptions.height = 64;
        rendererOptions.tier = tier;
        RenderWorld rendererWorld(scene);
        SceneRenderer renderer(context, shaders, rendererWorld, rendererOptions);
        EXPECT_EQ(renderer.litVariantCount(), GetParam().litVariants) << sw::tiers::tierName(tier);
    }
    EXPECT_EQ(context.validationMessages(), 0);
}

INSTANTIATE_TEST_SUITE_P(Scenes, CompiledVariants,
                         ::testing::Values(VariantCount{"assets/scenes/courtyard.gltf", 3},
                                           VariantCount{"assets/scenes/ramp_figures.gltf", 2},
                                           VariantCount{SW_SHARED_DIR "/assets/gltf-samples/Box.gltf", 1},
                                           VariantCount{SW_SHARED_DIR "/assets/gltf-samples/Triangle.gltf", 1}));

TEST(TierGate, AVariantOverItsTierIsRefusedWithTheRuleAndNumbers) {
    sw::shader::CompileOptions options;
    options.stage = Stage::Fragment;
    options.defines = {{"EXTRA_MAD", ""}};
    const fs::path file = fs::path(SW_SOURCE_DIR) / "shaders/tests/tiers/mad_chain.frag";
    const auto spirv = sw::shader::compileSource(sw::shader::readTextFile(file), file.string(), options);
    const ShaderVariant variant{"tests/tiers/mad_chain.frag", Stage::Fragment, options.defines, Tier::PS11};
    try {
        verifyTier(spirv, variant, file.string());
        FAIL() << "9 multiply-adds must not fit ps1.1";
    } catch (const TierViolation& error) {
        EXPECT_NE(std::string(error.what()).find("[ps1.1] 9 arithmetic slots, at most 8"), std::string::npos) << error.what();
    }
    EXPECT_NO_THROW(verifyTier(spirv, {variant.file, Stage::Fragment, options.defines, Tier::PS20}, file.string()));
}

} // namespace
