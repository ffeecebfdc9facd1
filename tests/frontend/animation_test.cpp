// Characters' animation: the rig read from the shipped model, cross-fade weights over
// time, the upper-body action layer's weight and mask, loops and one-shots, and the
// intent chosen from a character's state.
#include "anim/character_animator.hpp"
#include "play/character_presenter.hpp"

#include "animation_sampling.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <gtest/gtest.h>

#include <filesystem>

using namespace sw::game;

namespace {

const CharacterRig& prisoner() {
    static const CharacterRig rig = [] {
        const std::string file = std::string(SW_SOURCE_DIR) + "/assets/characters/prisoner.gltf";
        return CharacterRig(sw::scene::loadGltf(file), file);
    }();
    return rig;
}

std::array<float, kClipCount> durations() {
    std::array<float, kClipCount> d{};
    for (int c = 0; c < kClipCount; ++c) d[size_t(c)] = prisoner().animation(static_cast<Clip>(c)).duration;
    return d;
}

float angleBetween(const glm::quat& a, const glm::quat& b) {
    return 2.0f * std::acos(std::min(1.0f, std::abs(glm::dot(glm::normalize(a), glm::normalize(b)))));
}

int node(const char* name) { return prisoner().scene().findNode(name); }

} // namespace

TEST(CharacterRig, ShippedModelsHaveEveryClipAndTheUpperBodyMask) {
    const CharacterRig& rig = prisoner();
    for (int c = 0; c < kClipCount; ++c) EXPECT_GT(rig.animation(static_cast<Clip>(c)).duration, 0.0f) << c;
    EXPECT_TRUE(rig.upperBody(node("chest")));
    EXPECT_TRUE(rig.upperBody(node("gun")));
    EXPECT_TRUE(rig.upperBody(node("lower_arm_l")));
    EXPECT_FALSE(rig.upperBody(node("hips")));
    EXPECT_FALSE(rig.upperBody(node("lower_leg_r")));
}

TEST(CharacterRig, AModelWithoutAClipIsRefusedByName) {
    sw::scene::Scene scene = prisoner().scene();
    scene.animations.erase(scene.animations.begin() + scene.findAnimation("reload"));
    try {
        CharacterRig rig(scene, "broken.gltf");
        FAIL() << "accepted a model without a reload clip";
    } catch (const RigError& error) {
        EXPECT_STREQ(error.what(), "broken.gltf: no animation named 'reload'");
    }
}

TEST(AnimationLayer, CrossFadeWeightsRiseLinearlyAndSumToOne) {
    AnimationLayer layer(Clip::Idle);
    layer.advance(0.5f, durations());
    layer.play(Clip::Run, 0.2f);
    ASSERT_TRUE(layer.previous().has_value());
    EXPECT_EQ(layer.previous()->clip, Clip::Idle);
    EXPECT_FLOAT_EQ(layer.currentWeight(), 0.0f);
    layer.advance(0.05f, durations());
    EXPECT_NEAR(layer.currentWeight(), 0.25f, 1e-5f);
    EXPECT_NEAR(layer.previous()->time, 0.55f, 1e-5f); // the clip fading out keeps running
    layer.advance(0.05f, durations());
    EXPECT_NEAR(layer.currentWeight(), 0.5f, 1e-5f);
    layer.advance(0.1f, durations());
    EXPECT_FLOAT_EQ(layer.currentWeight(), 1.0f);
    EXPECT_FALSE(layer.previous().has_value());
}

TEST(AnimationLayer, ReplayingTheSameClipKeepsItsPhase) {
    AnimationLayer layer(Clip::Run);
    layer.advance(0.3f, durations());
    layer.play(Clip::Run, 0.2f);
    EXPECT_FALSE(layer.previous().has_value());
    EXPECT_NEAR(layer.current().time, 0.3f, 1e-6f);
}

TEST(AnimationLayer, LoopsWrapAndOneShotsHold) {
    const auto d = durations();
    AnimationLayer run(Clip::Run);
    run.advance(d[size_t(Clip::Run)] * 1.25f, d);
    EXPECT_NEAR(run.current().time, d[size_t(Clip::Run)] * 0.25f, 1e-5f);
    EXPECT_FALSE(run.finished(d));
    AnimationLayer jump(Clip::Jump);
    jump.advance(5.0f, d);
    EXPECT_FLOAT_EQ(jump.current().time, d[size_t(Clip::Jump)]);
    EXPECT_TRUE(jump.finished(d));
}

TEST(CharacterAnimator, FireFadesInOverTheUpperBodyOnlyAndFadesOut) {
    AnimationTiming timing;
    CharacterAnimator animator(prisoner(), timing);
    AnimationIntent running{Clip::Run, std::nullopt, false};
    animator.update(running, 0.3f);
    EXPECT_FLOAT_EQ(animator.upperWeight(), 0.0f);
    const auto runPose = animator.pose();

    AnimationIntent firing{Clip::Run, Clip::Fire, true};
    animator.update(firing, timing.actionFadeIn * 0.5f);
    EXPECT_NEAR(animator.upperWeight(), 0.5f, 1e-4f);
    firing.actionStarted = false;
    animator.update(firing, timing.actionFadeIn);
    EXPECT_FLOAT_EQ(animator.upperWeight(), 1.0f);

    // The legs keep running; the gun arm takes the fire clip's aim.
    const auto pose = animator.pose();
    std::vector<sw::scene::Transform> runNow = sw::scene::restPose(prisoner().scene());
    sw::scene::applyAnimation(prisoner().animation(Clip::Run), animator.lower().current().time, runNow);
    for (const char* leg : {"upper_leg_l", "lower_leg_r", "hips"})
        EXPECT_LT(angleBetween(pose[size_t(node(leg))].rotation, runNow[size_t(node(leg))].rotation), 1e-4f) << leg;
    std::vector<sw::scene::Transform> fireNow = sw::scene::restPose(prisoner().scene());
    sw::scene::applyAnimation(prisoner().animation(Clip::Fire), animator.upper().current().time, fireNow);
    EXPECT_LT(angleBetween(pose[size_t(node("upper_arm_r"))].rotation, fireNow[size_t(node("upper_arm_r"))].rotation), 1e-4f);
    EXPECT_GT(angleBetween(pose[size_t(node("upper_arm_r"))].rotation, runPose[size_t(node("upper_arm_r"))].rotation), 0.3f);

    // No more shots: once the clip has played out, the weight falls back to zero.
    // The fade out starts when the clip has played out, however the frame falls.
    const float left = prisoner().animation(Clip::Fire).duration - animator.upper().current().time;
    animator.update(running, left * 0.5f);
    EXPECT_FLOAT_EQ(animator.upperWeight(), 1.0f); // still playing
    animator.update(running, left * 0.5f + timing.actionFadeOut * 0.5f);
    EXPECT_NEAR(animator.upperWeight(), 0.5f, 1e-4f);
    animator.update(running, timing.actionFadeOut);
    EXPECT_FLOAT_EQ(animator.upperWeight(), 0.0f);
}

TEST(CharacterAnimator, ANewShotRestartsTheFireClip) {
    CharacterAnimator animator(prisoner());
    animator.update({Clip::Idle, Clip::Fire, true}, 0.2f);
    EXPECT_NEAR(animator.upper().current().time, 0.2f, 1e-5f);
    animator.update({Clip::Idle, Clip::Fire, true}, 0.05f);
    EXPECT_NEAR(animator.upper().current().time, 0.05f, 1e-5f);
}

TEST(CharacterAnimator, BlendedPosesStayValid) {
    CharacterAnimator animator(prisoner());
    const Clip sequence[] = {Clip::Run, Clip::Jump, Clip::Crouch, Clip::Idle, Clip::Run};
    for (int frame = 0; frame < 200; ++frame) {
        AnimationIntent intent{sequence[(frame / 17) % 5], frame % 23 < 5 ? std::optional<Clip>(Clip::Reload) : std::nullopt,
                               frame % 23 == 0};
        animator.update(intent, 1.0f / 60.0f);
        for (const auto& t : animator.pose()) {
            EXPECT_NEAR(glm::length(t.rotation), 1.0f, 1e-4f);
            EXPECT_TRUE(std::isfinite(t.translation.x + t.translation.y + t.translation.z));
        }
        EXPECT_GE(animator.lower().currentWeight(), 0.0f);
        EXPECT_LE(animator.lower().currentWeight(), 1.0f);
    }
}

TEST(CharacterIntent, StateChoosesTheClips) {
    EXPECT_EQ(intentFor(false, false, 3.0f, false, false).locomotion, Clip::Jump);
    EXPECT_EQ(intentFor(true, true, 3.0f, false, false).locomotion, Clip::Crouch);
    EXPECT_EQ(intentFor(true, false, -3.0f, false, false).locomotion, Clip::Run);
    EXPECT_EQ(intentFor(true, false, 0.1f, false, false).locomotion, Clip::Idle);
    EXPECT_EQ(intentFor(true, false, 0.0f, true, true).action, Clip::Reload); // a reload outranks the aim
    EXPECT_EQ(intentFor(true, false, 0.0f, false, true).action, Clip::Fire);
    EXPECT_FALSE(intentFor(true, false, 0.0f, false, false).action.has_value());
}

TEST(CharacterSkin, RootPlacesTheSkinnedBody) {
    const CharacterRig& rig = prisoner();
    const auto pose = sw::scene::restPose(rig.scene());
    const auto atOrigin = skinMatrices(rig, pose, glm::mat4(1.0f));
    const auto moved = skinMatrices(rig, pose, glm::translate(glm::mat4(1.0f), glm::vec3(5, 2, 0)));
    const glm::vec4 hip = atOrigin[0] * glm::vec4(0, 0.95f, 0, 1);
    const glm::vec4 hipMoved = moved[0] * glm::vec4(0, 0.95f, 0, 1);
    EXPECT_NEAR(hipMoved.x - hip.x, 5.0f, 1e-5f);
    EXPECT_NEAR(hipMoved.y - hip.y, 2.0f, 1e-5f);
}
