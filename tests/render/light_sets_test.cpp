// Per-draw light blocks (light_sets.hpp), the light count compiled into the lit variant,
// and the screen rectangle a per-light pass is scissored to.
#include "light_sets.hpp"
#include "variant_key.hpp"
#include "view.hpp"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cstring>

using namespace sw::render;
namespace gpu = sw::gpu;
using sw::tiers::Tier;

namespace {

gpu::PointLight lightAt(glm::vec3 position, float reach) {
    gpu::PointLight light{};
    light.positionRange = glm::vec4(position, reach);
    light.colorIntensity = glm::vec4(1.0f, 0.5f, 0.25f, 10.0f);
    light.passParams = glm::vec4(1.0f, 1.0f, 1.0f, 0.5f / reach);
    return light;
}

gpu::LightUniforms threeLights() {
    gpu::LightUniforms frame{};
    frame.pointLights[0] = lightAt({0, 0, 0}, 2.0f);
    frame.pointLights[1] = lightAt({10, 0, 0}, 2.0f);
    frame.pointLights[2] = lightAt({20, 0, 0}, 20.0f);
    frame.lightCount = glm::vec4(3.0f, 1.0f, 0.0f, 0.0f);
    return frame;
}

TEST(LightSets, AMaskHoldsExactlyTheLightsThatReachTheBox) {
    const gpu::LightUniforms frame = threeLights();
    EXPECT_EQ(lightMaskFor(frame, {{-1, -1, -1}, {1, 1, 1}}), 0b101u) << "light 0 inside, light 2's reach covers it";
    EXPECT_EQ(lightMaskFor(frame, {{11.5f, -1, -1}, {12.5f, 1, 1}}), 0b110u) << "1.5 m from light 1, within its 2 m";
    EXPECT_EQ(lightMaskFor(frame, {{12.5f, -1, -1}, {13, 1, 1}}), 0b100u) << "2.5 m from light 1: out of its reach";
    EXPECT_EQ(lightMaskFor(frame, {{41, 0, 0}, {42, 1, 1}}), 0u) << "21 m from light 2";
    EXPECT_EQ(allLightsMask(frame), 0b111u);
}

TEST(LightSets, EachSubsetKeepsTheFrameOrderAndZeroesTheRest) {
    const gpu::LightUniforms frame = threeLights();
    const auto blocks = lightSubsets(frame);
    EXPECT_EQ(0, std::memcmp(&blocks[allLightsMask(frame)], &frame, sizeof frame)) << "the full set is the frame's block";
    const gpu::LightUniforms& lastTwo = blocks[0b110];
    EXPECT_EQ(lastTwo.lightCount.x, 2.0f);
    EXPECT_EQ(lastTwo.lightCount.y, 0.0f) << "ps1.1's per-pixel light (the frame's first) is not in it";
    EXPECT_EQ(lastTwo.pointLights[0].positionRange, frame.pointLights[1].positionRange);
    EXPECT_EQ(lastTwo.pointLights[1].positionRange, frame.pointLights[2].positionRange);
    EXPECT_EQ(lastTwo.pointLights[2].colorIntensity, glm::vec4(0.0f)) << "unused slots add nothing";
    EXPECT_EQ(blocks[0b001].lightCount.y, 1.0f);
    EXPECT_EQ(blocks[0].lightCount.x, 0.0f);
}

TEST(LightSets, TheLitVariantCompilesTheLightCountInClampedToTheTier) {
    auto pointLightsDefine = [](Tier tier, uint32_t lights) -> std::string {
        for (const auto& define : VariantKey{tier, 0, lights}.defines(sw::shader::Stage::Fragment))
            if (define.name == "POINT_LIGHTS") return define.value;
        return "absent";
    };
    EXPECT_EQ(pointLightsDefine(Tier::PS30, 3), "3");
    EXPECT_EQ(pointLightsDefine(Tier::PS30, 9), std::to_string(SW_MAX_POINT_LIGHTS));
    EXPECT_EQ(pointLightsDefine(Tier::PS20, 3), "1") << "ps2.0 has slots for one";
    EXPECT_EQ(pointLightsDefine(Tier::PS20, 0), "0");
    EXPECT_EQ(pointLightsDefine(Tier::PS11, 3), "1") << "ps1.1 in one pass lights the nearest from its falloff volume";
    VariantKey multipass{Tier::PS11, 0, 3};
    multipass.ps11Multipass = true;
    for (const auto& define : multipass.defines(sw::shader::Stage::Fragment))
        EXPECT_NE(define.name, "POINT_LIGHTS") << "the multipass lighting adds its lights in passes and per vertex";
    for (const auto& define : VariantKey{Tier::PS11, kNormalMap | kAlphaMask, 3}.defines(sw::shader::Stage::Fragment))
        EXPECT_NE(define.name, "POINT_LIGHTS") << "a masked normal map leaves ps1.1 no texture read for the falloff";
    for (const auto& define : VariantKey{Tier::PS30, 0, 3}.defines(sw::shader::Stage::Vertex))
        EXPECT_NE(define.name, "POINT_LIGHTS") << "ps3.0's vertex stage ignores the count";
    bool ps20VertexSeesIt = false;
    for (const auto& define : VariantKey{Tier::PS20, 0, 3}.defines(sw::shader::Stage::Vertex))
        ps20VertexSeesIt |= define.name == "POINT_LIGHTS" && define.value == "1";
    EXPECT_TRUE(ps20VertexSeesIt) << "ps2.0's vertex stage passes the per-pixel light's half vector";
}

// Cones cost ps3.0's loop a dot product and a clamp per light: they compile in only for
// draws that a spot reaches, and only where a stage applies them.
TEST(LightSets, SpotConesCompileInOnlyForDrawsASpotReachesAtPs30) {
    gpu::LightUniforms frame = threeLights();
    for (uint32_t i = 0; i < 3; ++i) frame.pointLights[i].directionCone = glm::vec4(0, 0, 0, -2.0f); // points
    EXPECT_EQ(spotLightsMask(frame), 0u);
    frame.pointLights[1].directionCone = glm::vec4(0, -1, 0, 0.9f); // a spot, cos(outer) 0.9
    EXPECT_EQ(spotLightsMask(frame), 0b010u);
    auto hasSpotDefine = [](VariantKey key, sw::shader::Stage stage) {
        for (const auto& define : key.defines(stage))
            if (define.name == "SPOT_LIGHTS") return true;
        return false;
    };
    EXPECT_TRUE(hasSpotDefine({Tier::PS30, 0, 2, true}, sw::shader::Stage::Fragment));
    EXPECT_FALSE(hasSpotDefine({Tier::PS30, 0, 2, false}, sw::shader::Stage::Fragment));
    EXPECT_FALSE(hasSpotDefine({Tier::PS30, 0, 2, true}, sw::shader::Stage::Vertex));
    EXPECT_FALSE(hasSpotDefine({Tier::PS20, 0, 1, true}, sw::shader::Stage::Fragment)) << "ps2.0 lights spots as points";
    EXPECT_FALSE(hasSpotDefine({Tier::PS30, 0, 0, true}, sw::shader::Stage::Fragment)) << "no loop, no cones";
}

TEST(ScreenRect, CoversTheProjectedBoxAndClampsToTheTarget) {
    const glm::mat4 viewProjection = glm::orthoRH_ZO(-10.0f, 10.0f, -10.0f, 10.0f, -10.0f, 10.0f);
    const PixelRect centre = screenRect(viewProjection, {{-5, -5, -1}, {5, 5, 1}}, 200, 100);
    EXPECT_EQ(centre.x, 50);
    EXPECT_EQ(centre.y, 25);
    EXPECT_EQ(centre.width, 100u);
    EXPECT_EQ(centre.height, 50u);
    const PixelRect edge = screenRect(viewProjection, {{5, 5, -1}, {50, 50, 1}}, 200, 100);
    EXPECT_EQ(edge.x + static_cast<int32_t>(edge.width), 200) << "clamped to the target";
    EXPECT_EQ(screenRect(viewProjection, {{20, 20, -1}, {30, 30, 1}}, 200, 100).width, 0u) << "off screen: empty";
}

TEST(ScreenRect, ABoxAroundTheEyeCoversTheWholeTarget) {
    const glm::mat4 viewProjection = glm::perspectiveRH_ZO(1.0f, 1.0f, 0.1f, 100.0f);
    const PixelRect around = screenRect(viewProjection, {{-1, -1, -1}, {1, 1, 1}}, 64, 32);
    EXPECT_EQ(around.width, 64u);
    EXPECT_EQ(around.height, 32u);
}

} // namespace
