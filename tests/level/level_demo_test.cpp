// The bundled demo, assets/demos/prison_ship.replay, plays the shipped level from the
// spawn to the exit through World, the same way every time, moving in all four directions.
#include "level_test_support.hpp"
#include "sim/replay_file.hpp"
#include "sim/world.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace sw::game::test {
namespace {

struct DemoRun {
    WorldStatus status = WorldStatus::Playing;
    int deaths = 0;
    std::uint64_t steps = 0;
    std::uint64_t hash = 0;
    glm::vec2 lowest{0.0f}, highest{0.0f}; // the player's feet: min and max over the run
    float leftmostMoveFromSpawn = 0.0f;
    int enemiesKilled = 0;
};

DemoRun runDemo() {
    const Replay replay = readReplay(kShippedDemo);
    World world(shippedLevel().level, shippedWeapons(), replay.seed);
    DemoRun run;
    run.lowest = run.highest = world.player().feet;
    for (const InputFrame& frame : replay.frames) {
        world.step(frame);
        const glm::vec2 feet = world.player().feet;
        run.lowest = glm::min(run.lowest, feet);
        run.highest = glm::max(run.highest, feet);
        for (const GameEvent& event : world.events()) run.enemiesKilled += event.kind == EventKind::EnemyKilled ? 1 : 0;
        if (world.status() == WorldStatus::Complete) break;
    }
    run.status = world.status();
    run.deaths = world.deaths();
    run.steps = world.stepCount();
    run.hash = world.stateHash();
    return run;
}

TEST(LevelDemo, NamesTheShippedLevel) {
    EXPECT_EQ(readReplay(kShippedDemo).levelId, shippedLevel().level.id);
}

TEST(LevelDemo, CompletesTheLevelWithoutDying) {
    const DemoRun run = runDemo();
    EXPECT_EQ(run.status, WorldStatus::Complete);
    EXPECT_EQ(run.deaths, 0);
    EXPECT_GE(run.enemiesKilled, 2);
}

TEST(LevelDemo, MovesInAllFourDirections) {
    const DemoRun run = runDemo();
    const glm::vec2 spawn = shippedLevel().level.playerSpawn;
    EXPECT_LT(run.lowest.x, spawn.x - 15.0f);  // left, through the cell block
    EXPECT_GT(run.highest.x, spawn.x + 40.0f); // right, to the exit
    EXPECT_GT(run.highest.y, spawn.y + 5.0f);  // up, onto the gantry
    EXPECT_LT(run.lowest.y, spawn.y - 10.0f);  // down, the shaft and the engine room
}

TEST(LevelDemo, TwoRunsGiveTheSameStateHash) {
    const DemoRun first = runDemo();
    const DemoRun second = runDemo();
    EXPECT_EQ(first.steps, second.steps);
    EXPECT_EQ(first.hash, second.hash);
}

} // namespace
} // namespace sw::game::test
