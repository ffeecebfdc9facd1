// Skins and animations as loaded, sampled and skinned: the samples' data read back,
// each interpolation against values worked by hand, and skinning against the pose.
#include "gltf_test_support.hpp"

#include "animation_sampling.hpp"
#include "scene.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

namespace sw::scene::test {
namespace {

AnimationSampler sampler(Interpolation interpolation, std::vector<float> times, std::vector<glm::vec4> values) {
    AnimationSampler s;
    s.interpolation = interpolation;
    s.times = std::move(times);
    s.values = std::move(values);
    return s;
}

void expectNear(const glm::vec4& a, const glm::vec4& b, float tolerance = 1e-5f) {
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(a[c], b[c], tolerance) << "component " << c;
}

} // namespace

TEST(SkinAnimation, SimpleSkinLoadsItsSkinAndAnimation) {
    const Scene scene = loadGltf(samplePath("SimpleSkin.gltf").string());
    ASSERT_EQ(scene.skins.size(), 1u);
    EXPECT_EQ(scene.skins[0].joints, (std::vector<int>{1, 2}));
    EXPECT_EQ(scene.nodes[0].skin, 0);
    EXPECT_FLOAT_EQ(scene.skins[0].inverseBindMatrices[1][3][1], -1.0f); // translate(0, -1, 0)
    const Primitive& primitive = scene.meshes[0].primitives[0];
    ASSERT_TRUE(primitive.skinned());
    for (const glm::vec4& w : primitive.weights) EXPECT_NEAR(w.x + w.y + w.z + w.w, 1.0f, 1e-6f);
    ASSERT_EQ(scene.animations.size(), 1u);
    EXPECT_FLOAT_EQ(scene.animations[0].duration, 5.5f);
    EXPECT_EQ(scene.animations[0].channels[0].path, AnimationPath::Rotation);
}

TEST(SkinAnimation, RestPoseSkinningLeavesTheBindPoseInPlace) {
    const Scene scene = loadGltf(samplePath("SimpleSkin.gltf").string());
    const auto worlds = nodeWorlds(scene, restPose(scene));
    const auto joints = jointMatrices(scene.skins[0], worlds);
    const Primitive& primitive = scene.meshes[0].primitives[0];
    std::vector<Vertex> skinned(primitive.vertices.size());
    skinPrimitive(primitive, joints, skinned);
    for (size_t v = 0; v < skinned.size(); ++v)
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(skinned[v].position[c], primitive.vertices[v].position[c], 1e-5f) << v;
}

TEST(SkinAnimation, PosedSkinningFollowsTheJoint) {
    const Scene scene = loadGltf(samplePath("SimpleSkin.gltf").string());
    std::vector<Transform> pose = restPose(scene);
    pose[2].rotation = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 0, 1)); // the upper joint, at y = 1
    const auto joints = jointMatrices(scene.skins[0], nodeWorlds(scene, pose));
    const Primitive& primitive = scene.meshes[0].primitives[0];
    std::vector<Vertex> skinned(primitive.vertices.size());
    skinPrimitive(primitive, joints, skinned);
    for (size_t v = 0; v < skinned.size(); ++v) {
        const glm::vec3 p = primitive.vertices[v].position;
        const float upper = primitive.weights[v][1] * (primitive.joints[v][1] == 1 ? 1.0f : 0.0f) +
                            primitive.weights[v][0] * (primitive.joints[v][0] == 1 ? 1.0f : 0.0f);
        // Rotated 90 degrees about (0, 1, 0): (x, y) -> (1 - y, x + 1) ... blended with the rest position.
        const glm::vec3 rotated(1.0f - p.y, p.x + 1.0f, p.z);
        const glm::vec3 expected = glm::mix(p, rotated, upper);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(skinned[v].position[c], expected[c], 1e-5f) << "vertex " << v;
    }
}

TEST(SkinAnimation, LinearStepAndCubicSplineSampling) {
    const auto linear = sampler(Interpolation::Linear, {1.0f, 3.0f}, {glm::vec4(0, 0, 0, 0), glm::vec4(4, 8, -2, 0)});
    expectNear(sampleAnimation(linear, 2.0f, AnimationPath::Translation), {2, 4, -1, 0});
    expectNear(sampleAnimation(linear, 0.0f, AnimationPath::Translation), {0, 0, 0, 0}); // clamped before
    expectNear(sampleAnimation(linear, 9.0f, AnimationPath::Translation), {4, 8, -2, 0}); // and after
    const auto step = sampler(Interpolation::Step, {0.0f, 1.0f}, {glm::vec4(1), glm::vec4(2)});
    expectNear(sampleAnimation(step, 0.99f, AnimationPath::Scale), glm::vec4(1));
    // Cubic spline with zero tangents: smoothstep between the values.
    const auto cubic = sampler(Interpolation::CubicSpline, {0.0f, 2.0f},
                               {glm::vec4(0), glm::vec4(0), glm::vec4(0), glm::vec4(0), glm::vec4(10), glm::vec4(0)});
    expectNear(sampleAnimation(cubic, 0.5f, AnimationPath::Translation), glm::vec4(10.0f * (3 * 0.0625f - 2 * 0.015625f)));
    // Rotations: slerp the short way, unit length.
    const glm::quat a = glm::angleAxis(0.0f, glm::vec3(0, 1, 0)), b = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 1, 0));
    const auto rotation = sampler(Interpolation::Linear, {0.0f, 1.0f}, {{a.x, a.y, a.z, a.w}, {-b.x, -b.y, -b.z, -b.w}});
    const glm::vec4 half = sampleAnimation(rotation, 0.5f, AnimationPath::Rotation);
    const glm::quat expected = glm::angleAxis(glm::radians(45.0f), glm::vec3(0, 1, 0));
    EXPECT_NEAR(std::abs(glm::dot(glm::quat(half.w, half.x, half.y, half.z), expected)), 1.0f, 1e-5f);
    EXPECT_NEAR(glm::length(half), 1.0f, 1e-6f);
}

TEST(SkinAnimation, AppliedAnimationMovesTheNode) {
    const Scene scene = loadGltf(samplePath("SimpleSkin.gltf").string());
    std::vector<Transform> pose = restPose(scene);
    const Animation& animation = scene.animations[0];
    applyAnimation(animation, animation.duration * 0.3f, pose);
    EXPECT_GT(std::abs(pose[2].rotation.z), 0.01f);
    EXPECT_EQ(pose[1].translation, scene.nodes[1].trs.translation); // not animated
}

} // namespace sw::scene::test
