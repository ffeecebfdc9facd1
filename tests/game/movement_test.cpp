// Running, jumping (apex, variable height, coyote time, buffering) and crouching.
#include "test_support.hpp"

#include "sim/fixed_step.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace sw::game {
namespace {

using test::buttons;
using test::flatLevel;
using test::settledPlayer;
using test::stepWith;

// The highest the feet get when jump is held for holdSteps steps, then released.
float apexWithJumpHeldFor(int holdSteps, const PlayerTuning& tuning) {
    const Level level = flatLevel();
    Player player = settledPlayer(level, tuning);
    float apex = player.feet.y;
    for (int step = 0; step < 240; ++step) {
        stepWith(player, step < holdSteps ? buttons({Button::Jump}) : InputFrame{}, level, tuning);
        apex = std::max(apex, player.feet.y);
    }
    return apex;
}

TEST(Movement, AHeldJumpPeaksAtTheTunedApexHeight) {
    for (float apexHeight : {1.0f, 2.4f, 4.0f}) {
        PlayerTuning tuning;
        tuning.jumpApexHeight = apexHeight;
        EXPECT_NEAR(apexWithJumpHeldFor(1000, tuning), apexHeight, 0.03f) << "tuned apex " << apexHeight;
    }
}

TEST(Movement, ReleasingJumpEarlyJumpsLower) {
    const PlayerTuning tuning;
    const float full = apexWithJumpHeldFor(1000, tuning);
    const float tap = apexWithJumpHeldFor(3, tuning);
    const float half = apexWithJumpHeldFor(12, tuning);
    EXPECT_GT(tap, 0.1f);
    EXPECT_LT(tap, half);
    EXPECT_LT(half, full - 0.2f);
}

TEST(Movement, RunsAtRunSpeedAndCrouchWalksAtCrouchSpeed) {
    const Level level = flatLevel();
    const PlayerTuning tuning;
    Player runner = settledPlayer(level, tuning);
    Player croucher = settledPlayer(level, tuning);
    for (int step = 0; step < 60; ++step) {
        stepWith(runner, buttons({Button::Right}), level, tuning);
        stepWith(croucher, buttons({Button::Right, Button::Crouch}), level, tuning);
    }
    EXPECT_FLOAT_EQ(runner.velocity.x, tuning.runSpeed);
    EXPECT_FLOAT_EQ(croucher.velocity.x, tuning.crouchSpeed);
    EXPECT_TRUE(croucher.crouching);
    EXPECT_FLOAT_EQ(croucher.box(tuning).max.y - croucher.box(tuning).min.y, tuning.crouchingHeight);
}

TEST(Movement, CannotStandUpUnderALowCeiling) {
    Level level = flatLevel();
    const PlayerTuning tuning;
    // A 1.4 m high tunnel starting at x = 2: crouch-walk in, release crouch inside.
    level.solids.push_back(test::solid(2.0f, 1.4f, 20.0f, 3.0f));
    Player player = settledPlayer(level, tuning);
    for (int step = 0; step < 120; ++step) stepWith(player, buttons({Button::Right, Button::Crouch}), level, tuning);
    ASSERT_GT(player.feet.x, 4.0f);
    stepWith(player, {}, level, tuning);
    EXPECT_TRUE(player.crouching);
    for (int step = 0; step < 200; ++step) stepWith(player, buttons({Button::Left}), level, tuning);
    EXPECT_LT(player.feet.x, 1.0f);
    EXPECT_FALSE(player.crouching); // out of the tunnel it stands up by itself
}

// A ledge: the floor ends at x = 0; the player runs right off it.
Level ledgeLevel() {
    Level level = flatLevel();
    level.solids = {test::solid(-100.0f, -1.0f, 0.0f, 0.0f), test::solid(-100.0f, -30.0f, 100.0f, -29.0f)};
    return level;
}

// Runs right off the ledge, presses jump on step `pressStep` (counted from the start),
// returns the vertical speed right after that step.
float verticalSpeedAfterJumpOnStep(int pressStep, const PlayerTuning& tuning) {
    const Level level = ledgeLevel();
    Player player = settledPlayer(level, tuning, {-2.0f, 0.0f});
    for (int step = 0; step <= pressStep; ++step) {
        const bool press = step == pressStep;
        stepWith(player, press ? buttons({Button::Right, Button::Jump}) : buttons({Button::Right}), level, tuning);
    }
    return player.velocity.y;
}

int firstAirborneStep(const PlayerTuning& tuning) {
    const Level level = ledgeLevel();
    Player player = settledPlayer(level, tuning, {-2.0f, 0.0f});
    for (int step = 0; step < 200; ++step) {
        stepWith(player, buttons({Button::Right}), level, tuning);
        if (!player.grounded) return step;
    }
    return -1;
}

TEST(Movement, CoyoteTimeAllowsAJumpForExactlyTheTunedStepsAfterLeavingALedge) {
    for (int coyoteSteps : {0, 3, 6}) {
        PlayerTuning tuning;
        tuning.coyoteSteps = coyoteSteps;
        const int airborne = firstAirborneStep(tuning);
        ASSERT_GT(airborne, 0);
        for (int late = 1; late <= coyoteSteps; ++late)
            EXPECT_GT(verticalSpeedAfterJumpOnStep(airborne + late, tuning), 0.0f) << coyoteSteps << " coyote, " << late << " late";
        EXPECT_LT(verticalSpeedAfterJumpOnStep(airborne + coyoteSteps + 1, tuning), 0.0f) << coyoteSteps << " coyote, one too late";
    }
}

TEST(Movement, NoDoubleJumpInTheAir) {
    const Level level = flatLevel();
    const PlayerTuning tuning;
    Player player = settledPlayer(level, tuning);
    for (int step = 0; step < 26; ++step) stepWith(player, buttons({Button::Jump}), level, tuning); // past the apex
    for (int step = 0; step < 2; ++step) stepWith(player, {}, level, tuning);
    ASSERT_LT(player.velocity.y, 0.0f); // falling
    ASSERT_FALSE(player.grounded);
    const float before = player.velocity.y;
    stepWith(player, buttons({Button::Jump}), level, tuning);
    EXPECT_LT(player.velocity.y, before + 0.01f);
}

// Falls from 3 m; returns the step after which the player first stands on the floor,
// with an optional jump press on pressStep.
struct FallResult {
    int landingStep = -1;
    bool jumpedRightAfterLanding = false;
};

FallResult fallWithJumpPressedOn(int pressStep, const PlayerTuning& tuning) {
    const Level level = flatLevel();
    Player player;
    player.feet = {0.0f, 3.0f};
    FallResult result;
    for (int step = 0; step < 200; ++step) {
        stepWith(player, step == pressStep ? buttons({Button::Jump}) : InputFrame{}, level, tuning);
        if (result.landingStep < 0 && player.grounded) result.landingStep = step;
        if (result.landingStep >= 0 && step == result.landingStep + 1) result.jumpedRightAfterLanding = player.velocity.y > 0.0f;
    }
    return result;
}

TEST(Movement, AJumpPressedShortlyBeforeLandingIsBuffered) {
    for (int bufferSteps : {0, 4, 6}) {
        PlayerTuning tuning;
        tuning.jumpBufferSteps = bufferSteps;
        const int landing = fallWithJumpPressedOn(-1, tuning).landingStep;
        ASSERT_GT(landing, bufferSteps + 1);
        // The first step on the ground is landing + 1: a press this many steps before it still jumps.
        EXPECT_TRUE(fallWithJumpPressedOn(landing + 1 - bufferSteps, tuning).jumpedRightAfterLanding) << bufferSteps;
        EXPECT_FALSE(fallWithJumpPressedOn(landing - bufferSteps, tuning).jumpedRightAfterLanding) << bufferSteps;
    }
}

TEST(Movement, AimFollowsTheInputAndFacingFollowsTheAim) {
    const Level level = flatLevel();
    const PlayerTuning tuning;
    Player player = settledPlayer(level, tuning);
    stepWith(player, buttons({Button::Right}, {-3.0f, 4.0f}), level, tuning); // runs right, aims back-left
    EXPECT_NEAR(player.aim.x, -0.6f, 1e-5f);
    EXPECT_NEAR(player.aim.y, 0.8f, 1e-5f);
    EXPECT_EQ(player.facing, -1);
    stepWith(player, buttons({Button::Right}), level, tuning); // no aim: faces the way it runs
    EXPECT_EQ(player.facing, 1);
    EXPECT_FLOAT_EQ(player.aim.x, 1.0f);
}

} // namespace
} // namespace sw::game
