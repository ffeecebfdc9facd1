// The context's pipeline store: a renderer built again, or a tier switched back to, asks
// the driver for nothing, and draws what it drew the first time; whatever reaches the
// driver differently (a format, a shader, a layout, a name) is another pipeline.
#include "fullscreen.hpp"
#include "graphics_pipeline.hpp"
#include "headless.hpp"
#include "post_contracts.h"
#include "single_set.hpp"
#include "test_gpu.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <utility>
#include <vector>

namespace sw::render {
namespace {

namespace fs = std::filesystem;

RenderSettings courtyardSettings(tiers::Tier tier) {
    RenderSettings options;
    options.width = 160;
    options.height = 120;
    options.tier = tier;
    options.post = {{"glow", ""}, {"edges", ""}};
    return options;
}

Rgba8Image draw(test::TestGpu& gpu, const RenderWorld& world, tiers::Tier tier) {
    SceneRenderer renderer(gpu.context, gpu.shaders, world, courtyardSettings(tier));
    return renderHeadless(gpu.context, renderer, 2).image;
}

TEST(PipelineStore, ARendererBuiltAgainCompilesNothingAndDrawsTheSamePicture) {
    const scene::Scene scene = scene::loadGltf((fs::path(SW_SOURCE_DIR) / "assets/scenes/courtyard.gltf").string());
    const RenderWorld world(scene);
    test::TestGpu gpu;
    const Rgba8Image first = draw(gpu, world, tiers::Tier::PS20);
    const uint32_t builtAtFirst = gpu.context.pipelines().counts().pipelinesBuilt;
    EXPECT_GT(builtAtFirst, 5u) << "scene, shadow, particle and post pipelines";

    const Rgba8Image ps11 = draw(gpu, world, tiers::Tier::PS11);
    const uint32_t builtWithPs11 = gpu.context.pipelines().counts().pipelinesBuilt;
    EXPECT_GT(builtWithPs11, builtAtFirst) << "ps1.1 compiles its own variants";

    const Rgba8Image again = draw(gpu, world, tiers::Tier::PS20);
    EXPECT_EQ(gpu.context.pipelines().counts().pipelinesBuilt, builtWithPs11) << "ps2.0 again: every pipeline held";
    ASSERT_EQ(again.width, first.width);
    ASSERT_EQ(again.height, first.height);
    EXPECT_EQ(again.pixels, first.pixels);
    EXPECT_EQ(gpu.context.validationMessages(), 0);

    // A key that missed something would hand ps1.1 a pipeline ps2.0 made: ps1.1 drawn with
    // an empty store draws what it drew after ps2.0.
    test::TestGpu fresh;
    EXPECT_EQ(draw(fresh, world, tiers::Tier::PS11).pixels, ps11.pixels);
    EXPECT_EQ(fresh.context.validationMessages(), 0);
}

// The upscale pass's set and shaders, built by hand so that one thing at a time differs.
struct UpscaleParts {
    vk::SingleSet set;
    vk::ShaderCode vertex, fragment;

    explicit UpscaleParts(test::TestGpu& gpu, VkShaderStageFlags sampledBy = VK_SHADER_STAGE_FRAGMENT_BIT) {
        const VkDescriptorSetLayoutBinding binding{SW_UPSCALE_BINDING_FRAME, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
                                                   sampledBy, nullptr};
        const VkPushConstantRange range{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(gpu::UpscalePush)};
        set = vk::SingleSet(gpu.context, {&binding, 1u}, range, "store test set");
        vertex = gpu.shaders.get({"post_fullscreen.vert", shader::Stage::Vertex, {}, tiers::Tier::PS20}).code();
        fragment = gpu.shaders.get({"post_upscale.frag", shader::Stage::Fragment, {}, tiers::Tier::PS20}).code();
    }
    vk::StoredPipeline pipeline(test::TestGpu& gpu, VkFormat color, const char* name = "store test") const {
        return FullScreenTriangle::pipeline(gpu.context, set.pipelineLayout.get(), vertex, fragment, color, name);
    }
};

TEST(PipelineStore, WhatReachesTheDriverDifferentlyIsAnotherPipeline) {
    test::TestGpu gpu;
    const UpscaleParts parts(gpu);
    const UpscaleParts sameParts(gpu);
    EXPECT_EQ(sameParts.set.setLayout.get(), parts.set.setLayout.get()) << "the same bindings and name: one set layout";
    EXPECT_EQ(sameParts.set.pipelineLayout.get(), parts.set.pipelineLayout.get());
    const UpscaleParts wider(gpu, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT);
    EXPECT_NE(wider.set.setLayout.get(), parts.set.setLayout.get()) << "another stage mask: another set layout";
    EXPECT_NE(wider.set.pipelineLayout.get(), parts.set.pipelineLayout.get());

    const uint32_t before = gpu.context.pipelines().counts().pipelinesBuilt;
    const VkPipeline rgba = parts.pipeline(gpu, VK_FORMAT_R8G8B8A8_UNORM).get();
    EXPECT_EQ(sameParts.pipeline(gpu, VK_FORMAT_R8G8B8A8_UNORM).get(), rgba) << "the same description from another owner";
    EXPECT_EQ(gpu.context.pipelines().counts().pipelinesBuilt, before + 1);
    EXPECT_NE(parts.pipeline(gpu, VK_FORMAT_B8G8R8A8_UNORM).get(), rgba) << "another colour format";
    EXPECT_NE(parts.pipeline(gpu, VK_FORMAT_R8G8B8A8_UNORM, "store test, renamed").get(), rgba)
        << "another name: a debugger shows each pass's own";
    EXPECT_NE(wider.pipeline(gpu, VK_FORMAT_R8G8B8A8_UNORM).get(), rgba) << "another layout";
    const auto withFragment = [&](tiers::Tier tier) {
        const vk::ShaderCode fragment = gpu.shaders.get({"post_upscale.frag", shader::Stage::Fragment, {}, tier}).code();
        return FullScreenTriangle::pipeline(gpu.context, parts.set.pipelineLayout.get(), parts.vertex, fragment,
                                            VK_FORMAT_R8G8B8A8_UNORM, "store test")
            .get();
    };
    EXPECT_NE(withFragment(tiers::Tier::PS11), rgba) << "another shader: ps1.1 upscales with one bilinear tap";
    EXPECT_EQ(withFragment(tiers::Tier::PS30), rgba) << "ps3.0 compiles to the same code as ps2.0: one pipeline";
    EXPECT_EQ(gpu.context.pipelines().counts().pipelinesBuilt, before + 5);
    EXPECT_EQ(gpu.context.validationMessages(), 0);
}

// Each field of a description, changed alone, is another pipeline.
TEST(PipelineStore, EachFieldOfADescriptionIsPartOfItsKey) {
    test::TestGpu gpu;
    const UpscaleParts parts(gpu);
    const VkVertexInputBindingDescription binding = FullScreenTriangle::binding();
    const VkVertexInputBindingDescription widerBinding{0, 4 * sizeof(float), VK_VERTEX_INPUT_RATE_VERTEX};
    const VkVertexInputAttributeDescription attribute = FullScreenTriangle::attribute();
    const VkVertexInputAttributeDescription offsetAttribute{0, 0, VK_FORMAT_R32G32_SFLOAT, 2 * sizeof(float)};
    const vk::DepthBias bias{1.0f, 1.0f}, otherBias{1.0f, 2.0f};
    const auto base = [&] {
        vk::GraphicsPipelineDesc desc;
        desc.layout = parts.set.pipelineLayout.get();
        desc.vertex = parts.vertex;
        desc.fragment = parts.fragment;
        desc.bindings = {&binding, 1};
        desc.attributes = {&attribute, 1};
        desc.cull = VK_CULL_MODE_NONE;
        desc.depthTest = desc.depthWrite = false;
        desc.color = VK_FORMAT_R8G8B8A8_UNORM;
        desc.depth = VK_FORMAT_D32_SFLOAT;
        desc.name = "store field test";
        return desc;
    };
    const VkPipeline original = vk::createGraphicsPipeline(gpu.context, base()).get();
    EXPECT_EQ(vk::createGraphicsPipeline(gpu.context, base()).get(), original);
    const std::vector<std::pair<const char*, void (*)(vk::GraphicsPipelineDesc&)>> changes{
        {"topology", [](vk::GraphicsPipelineDesc& d) { d.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_STRIP; }},
        {"cull", [](vk::GraphicsPipelineDesc& d) { d.cull = VK_CULL_MODE_BACK_BIT; }},
        {"depth test", [](vk::GraphicsPipelineDesc& d) { d.depthTest = true; }},
        {"depth write", [](vk::GraphicsPipelineDesc& d) { d.depthWrite = true; }},
        {"blend", [](vk::GraphicsPipelineDesc& d) { d.blend = vk::Blend::Additive; }},
        {"depth format", [](vk::GraphicsPipelineDesc& d) { d.depth = VK_FORMAT_D16_UNORM; }},
        {"no fragment shader", [](vk::GraphicsPipelineDesc& d) { d.fragment = {}; }},
    };
    std::vector<VkPipeline> seen{original};
    const auto expectNew = [&](const char* what, const vk::GraphicsPipelineDesc& desc) {
        const VkPipeline made = vk::createGraphicsPipeline(gpu.context, desc).get();
        EXPECT_EQ(std::count(seen.begin(), seen.end(), made), 0) << what;
        seen.push_back(made);
    };
    for (const auto& [what, change] : changes) {
        vk::GraphicsPipelineDesc desc = base();
        change(desc);
        expectNew(what, desc);
    }
    vk::GraphicsPipelineDesc desc = base();
    desc.depthBias = &bias;
    expectNew("a depth bias", desc);
    desc.depthBias = &otherBias;
    expectNew("another depth bias", desc);
    desc = base();
    desc.bindings = {&widerBinding, 1};
    expectNew("a binding's stride", desc);
    desc = base();
    desc.attributes = {&offsetAttribute, 1};
    expectNew("an attribute's offset", desc);
    EXPECT_EQ(gpu.context.validationMessages(), 0);
}

TEST(PipelineStore, AModuleWithoutTheHashOfItsCodeIsRefused) {
    // A key of the handle alone would hand a pipeline to a later module that reuses it.
    const vk::ShaderCode unhashed{reinterpret_cast<VkShaderModule>(uintptr_t{0x1234}), 0};
    vk::StoreKey key("test");
    EXPECT_THROW(key.add(unhashed), std::logic_error);
    EXPECT_NO_THROW(key.add(vk::ShaderCode{}));
}

} // namespace
} // namespace sw::render
