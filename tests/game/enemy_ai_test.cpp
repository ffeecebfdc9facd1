// Perception (line of sight, view cone, range) and tactics (cover or close in), then
// the same decisions inside a running world; death and respawn at checkpoints.
#include "test_support.hpp"

#include "sim/enemy_ai.hpp"

#include <gtest/gtest.h>

namespace sw::game {
namespace {

using test::shippedWeapons;
using test::solid;

const EnemyTuning kTuning;

TEST(EnemyPerception, SeesThePlayerInFrontInRangeWithAClearLine) {
    const Level level = test::flatLevel();
    EXPECT_TRUE(canSee(level, {0.0f, 1.5f}, 1, {8.0f, 1.3f}, false, kTuning));
}

TEST(EnemyPerception, DoesNotSeeThroughWalls) {
    Level level = test::flatLevel();
    level.solids.push_back(solid(4.0f, 0.0f, 4.3f, 3.0f));
    EXPECT_FALSE(canSee(level, {0.0f, 1.5f}, 1, {8.0f, 1.3f}, false, kTuning));
    EXPECT_FALSE(canSee(level, {0.0f, 1.5f}, 1, {8.0f, 1.3f}, true, kTuning)) << "not even when already tracking";
    // A one-way platform is a thin balcony: it does not block sight.
    level.solids.back() = {{{2.0f, 1.2f}, {6.0f, 1.4f}}, true};
    EXPECT_TRUE(canSee(level, {0.0f, 1.5f}, 1, {8.0f, 1.3f}, false, kTuning));
}

TEST(EnemyPerception, APatrollingGuardDoesNotSeeBehindHimButATrackingOneDoes) {
    const Level level = test::flatLevel();
    EXPECT_FALSE(canSee(level, {0.0f, 1.5f}, -1, {8.0f, 1.3f}, false, kTuning));
    EXPECT_TRUE(canSee(level, {0.0f, 1.5f}, -1, {8.0f, 1.3f}, true, kTuning));
}

TEST(EnemyPerception, DoesNotSeeBeyondTheViewRange) {
    const Level level = test::flatLevel();
    const float range = kTuning.viewRange;
    EXPECT_TRUE(canSee(level, {0.0f, 1.3f}, 1, {range - 0.1f, 1.3f}, false, kTuning));
    EXPECT_FALSE(canSee(level, {0.0f, 1.3f}, 1, {range + 0.1f, 1.3f}, false, kTuning));
}

TEST(EnemyTactics, ALongRangeGuardWithinRangeTakesNearbyCover) {
    const std::vector<CoverPoint> cover{{{3.0f, 0.0f}, 1}, {{-4.0f, 0.0f}, 1}};
    const float rifleRange = shippedWeapons()[WeaponId::Rifle].range;
    const TacticChoice choice = chooseTactic({0.0f, 0.0f}, {12.0f, 0.0f}, rifleRange, 1.0f, cover, kTuning);
    EXPECT_EQ(choice.tactic, Tactic::TakeCover);
    EXPECT_EQ(choice.coverIndex, 0) << "the nearer usable cover";
}

TEST(EnemyTactics, AShortRangeGuardOutOfRangeClosesInDespiteCover) {
    const std::vector<CoverPoint> cover{{{3.0f, 0.0f}, 1}};
    const float shotgunRange = shippedWeapons()[WeaponId::Shotgun].range;
    const float far = shotgunRange * kTuning.preferredRangeFraction + 2.0f;
    EXPECT_EQ(chooseTactic({0.0f, 0.0f}, {far, 0.0f}, shotgunRange, 1.0f, cover, kTuning).tactic, Tactic::CloseIn);
    // Badly hurt, the same guard takes the cover instead.
    EXPECT_EQ(chooseTactic({0.0f, 0.0f}, {far, 0.0f}, shotgunRange, kTuning.coverHealthFraction * 0.5f, cover, kTuning).tactic,
              Tactic::TakeCover);
}

TEST(EnemyTactics, CoverOnTheWrongSideFarAwayOrOnAnotherFloorIsIgnored) {
    const float range = shippedWeapons()[WeaponId::Pistol].range;
    const glm::vec2 target{8.0f, 0.0f};
    const std::vector<CoverPoint> wrongSide{{{2.0f, 0.0f}, -1}};
    const std::vector<CoverPoint> tooFar{{{-kTuning.coverSearchRadius - 1.0f, 0.0f}, 1}};
    const std::vector<CoverPoint> upstairs{{{2.0f, 3.0f}, 1}};
    for (const auto* cover : {&wrongSide, &tooFar, &upstairs})
        EXPECT_EQ(chooseTactic({0.0f, 0.0f}, target, range, 1.0f, *cover, kTuning).tactic, Tactic::HoldPosition);
}

// A guard at x = 10 patrolling towards the player at x = 0.
World guardWorld(WeaponId weapon, bool wallBetween) {
    Level level = test::flatLevel();
    level.enemies = {{{10.0f, 0.0f}, weapon, 6.0f, 10.0f, 0}};
    if (wallBetween) level.solids.push_back(solid(5.0f, 0.0f, 5.5f, 4.0f));
    return World(level, shippedWeapons(), 3);
}

TEST(EnemyInWorld, NoticesAVisiblePlayerAndShootsAfterTheReactionTime) {
    World world = guardWorld(WeaponId::Pistol, false);
    int noticed = -1;
    int firstShot = -1;
    for (int step = 0; step < 240 && firstShot < 0; ++step) {
        world.step({});
        if (noticed < 0 && world.enemies()[0].mode == EnemyMode::Engage) noticed = step;
        for (const GameEvent& event : world.events())
            if (event.kind == EventKind::Shot && event.subject == 0) firstShot = step;
    }
    ASSERT_GE(noticed, 0);
    EXPECT_LT(noticed, 10) << "he walks towards the player and sees him at once";
    EXPECT_EQ(firstShot, noticed + kTuning.reactionSteps);
}

TEST(EnemyInWorld, DoesNotNoticeAPlayerBehindAWall) {
    World world = guardWorld(WeaponId::Pistol, true);
    for (int step = 0; step < 600; ++step) world.step({});
    EXPECT_EQ(world.enemies()[0].mode, EnemyMode::Patrol);
    EXPECT_EQ(world.player().health, world.config().player.maxHealth);
}

TEST(EnemyInWorld, AShotgunGuardClosesInToItsPreferredRange) {
    World world = guardWorld(WeaponId::Shotgun, false);
    for (int step = 0; step < 300; ++step) world.step({});
    const float preferred = shippedWeapons()[WeaponId::Shotgun].range * kTuning.preferredRangeFraction;
    EXPECT_LE(world.enemies()[0].feet.x, preferred + 0.5f);
    EXPECT_GT(world.enemies()[0].feet.x, 1.0f);
}

TEST(EnemyInWorld, AGuardShotFromBehindTurnsAndEngages) {
    Level level = test::flatLevel();
    level.enemies = {{{6.0f, 0.0f}, WeaponId::Pistol, 6.0f, 12.0f, 0}}; // walks away from the player
    World world(level, shippedWeapons(), 3);
    for (int step = 0; step < 5; ++step) world.step({});
    ASSERT_EQ(world.enemies()[0].facing, 1);
    ASSERT_EQ(world.enemies()[0].mode, EnemyMode::Patrol);
    world.step(test::buttons({Button::Fire}, {1.0f, 0.0f}));
    EXPECT_EQ(world.enemies()[0].facing, -1);
    EXPECT_EQ(world.enemies()[0].mode, EnemyMode::Engage);
}

TEST(Respawn, ThePlayerDiesAndRespawnsAtTheLastCheckpointReached) {
    Level level = test::flatLevel();
    level.checkpoints = {{{{3.0f, 0.0f}, {4.0f, 2.0f}}, {3.5f, 0.0f}}};
    World world(level, shippedWeapons(), 1);
    for (int step = 0; step < 60; ++step) world.step(test::buttons({Button::Right}));
    ASSERT_EQ(world.activeCheckpoint(), 0);
    world.mutablePlayer().feet.y = level.killPlaneY - 1.0f; // fall out of the level
    world.step({});
    EXPECT_FALSE(world.player().alive());
    EXPECT_EQ(world.deaths(), 1);
    for (int step = 0; step < world.config().player.respawnDelaySteps; ++step) world.step({});
    EXPECT_TRUE(world.player().alive());
    EXPECT_EQ(world.player().health, world.config().player.maxHealth);
    EXPECT_FLOAT_EQ(world.player().feet.x, 3.5f);
}

} // namespace
} // namespace sw::game
