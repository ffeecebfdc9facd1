// Swept-box collision: no tunnelling, floors, ceilings, walls, one-way platforms.
#include "test_support.hpp"

#include "sim/collision.hpp"

#include <gtest/gtest.h>

namespace sw::game {
namespace {

using test::buttons;
using test::solid;
using test::stepWith;

TEST(Collision, AFastBoxStopsAtAThinWallInsteadOfTunnelling) {
    const std::vector<Solid> solids{solid(10.0f, 0.0f, 10.05f, 5.0f)};
    for (float distance : {5.0f, 20.0f, 1000.0f, 1.0e6f}) {
        const MoveResult moved = moveBox({0.0f, 1.0f}, 0.8f, 1.8f, {distance, 0.0f}, solids);
        if (distance < 9.6f) {
            EXPECT_FALSE(moved.hitWall);
            EXPECT_FLOAT_EQ(moved.feet.x, distance);
        } else {
            EXPECT_TRUE(moved.hitWall) << distance;
            EXPECT_FLOAT_EQ(moved.feet.x, 10.0f - 0.4f) << distance;
        }
    }
    // And from the other side.
    const MoveResult back = moveBox({20.0f, 1.0f}, 0.8f, 1.8f, {-1000.0f, 0.0f}, solids);
    EXPECT_FLOAT_EQ(back.feet.x, 10.05f + 0.4f);
}

TEST(Collision, AFastFallStopsOnAThinFloor) {
    const std::vector<Solid> solids{solid(-5.0f, -0.02f, 5.0f, 0.0f)};
    const MoveResult moved = moveBox({0.0f, 50.0f}, 0.8f, 1.8f, {0.3f, -500.0f}, solids);
    EXPECT_TRUE(moved.hitFloor);
    EXPECT_FLOAT_EQ(moved.feet.y, 0.0f);
    EXPECT_FLOAT_EQ(moved.feet.x, 0.3f);
}

TEST(Collision, APlayerAtTerminalVelocityLandsOnAThinFloor) {
    Level level = test::flatLevel();
    level.solids = {solid(-5.0f, -0.01f, 5.0f, 0.0f)};
    PlayerTuning tuning;
    tuning.maxFallSpeed = 3000.0f; // 50 m per step, 5000 times the floor's thickness
    Player player;
    player.feet = {0.0f, 100.0f};
    player.velocity.y = -tuning.maxFallSpeed;
    for (int step = 0; step < 10; ++step) stepWith(player, {}, level, tuning);
    EXPECT_TRUE(player.grounded);
    EXPECT_FLOAT_EQ(player.feet.y, 0.0f);
}

TEST(Collision, StandingStillOnTheGroundStaysExactlyOnIt) {
    const Level level = test::flatLevel();
    const PlayerTuning tuning;
    Player player;
    player.feet = {0.0f, 1.0f};
    for (int step = 0; step < 600; ++step) {
        stepWith(player, {}, level, tuning);
        if (step > 60) {
            ASSERT_TRUE(player.grounded) << step;
            ASSERT_FLOAT_EQ(player.feet.y, 0.0f) << step;
        }
    }
}

TEST(Collision, RunningAlongTheFloorDoesNotSnagAtBoxSeams) {
    Level level = test::flatLevel();
    level.solids = {solid(-10.0f, -1.0f, 0.0f, 0.0f), solid(0.0f, -1.0f, 10.0f, 0.0f)}; // two boxes meet at x = 0
    const PlayerTuning tuning;
    Player player = test::settledPlayer(level, tuning, {-5.0f, 0.0f});
    for (int step = 0; step < 90; ++step) stepWith(player, buttons({Button::Right}), level, tuning);
    EXPECT_GT(player.feet.x, 3.0f);
    EXPECT_TRUE(player.grounded);
}

TEST(Collision, ACeilingStopsAJumpAndTheFallStartsAtOnce) {
    Level level = test::flatLevel();
    level.solids.push_back(solid(-5.0f, 2.5f, 5.0f, 3.0f));
    const PlayerTuning tuning;
    Player player = test::settledPlayer(level, tuning);
    bool hitHead = false;
    for (int step = 0; step < 60; ++step) {
        stepWith(player, buttons({Button::Jump}), level, tuning);
        ASSERT_LE(player.feet.y + tuning.standingHeight, 2.5f + 1e-4f);
        if (player.feet.y + tuning.standingHeight > 2.5f - 1e-4f) {
            hitHead = true;
            EXPECT_LE(player.velocity.y, 0.0f);
        }
    }
    EXPECT_TRUE(hitHead);
}

TEST(Collision, WallsStopRunning) {
    Level level = test::flatLevel();
    level.solids.push_back(solid(3.0f, 0.0f, 3.5f, 4.0f));
    const PlayerTuning tuning;
    Player player = test::settledPlayer(level, tuning);
    for (int step = 0; step < 120; ++step) stepWith(player, buttons({Button::Right}), level, tuning);
    EXPECT_FLOAT_EQ(player.feet.x, 3.0f - tuning.width * 0.5f);
    EXPECT_FLOAT_EQ(player.velocity.x, 0.0f);
}

TEST(Collision, OneWayPlatformsAreJumpedThroughAndStoodOn) {
    Level level = test::flatLevel();
    level.solids.push_back({{{-3.0f, 1.8f}, {3.0f, 2.0f}}, true});
    const PlayerTuning tuning;
    Player player = test::settledPlayer(level, tuning);
    for (int step = 0; step < 120; ++step) stepWith(player, buttons({Button::Jump}), level, tuning);
    EXPECT_TRUE(player.grounded);
    EXPECT_FLOAT_EQ(player.feet.y, 2.0f); // up through it, then landed on top
    // From the side a one-way platform does not block.
    const MoveResult sideways = moveBox({-6.0f, 1.0f}, 0.8f, 1.8f, {10.0f, 0.0f}, level.solids);
    EXPECT_FALSE(sideways.hitWall);
}

TEST(Collision, RayHitsTheNearestBoxFaceAndMissesBoxesBesideIt) {
    const Aabb box{{2.0f, -1.0f}, {3.0f, 1.0f}};
    const auto hit = rayHitDistance({0.0f, 0.0f}, {1.0f, 0.0f}, 100.0f, box);
    ASSERT_TRUE(hit);
    EXPECT_FLOAT_EQ(*hit, 2.0f);
    EXPECT_FALSE(rayHitDistance({0.0f, 0.0f}, {0.0f, 1.0f}, 100.0f, box));
    EXPECT_FALSE(rayHitDistance({0.0f, 0.0f}, {1.0f, 0.0f}, 1.5f, box)); // out of range
    EXPECT_FALSE(rayHitDistance({0.0f, 0.0f}, {-1.0f, 0.0f}, 100.0f, box)); // behind
}

} // namespace
} // namespace sw::game
