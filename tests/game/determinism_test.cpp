// The game is a pure function of (level, weapon table, seed, inputs): the built-in
// demo completes the test level, twice with the same hash, at any frame pacing, and
// any change to one input or to the seed changes the hash.
#include "test_support.hpp"

#include "sim/fixed_step.hpp"
#include "sim/test_level.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

namespace sw::game {
namespace {

struct RunResult {
    WorldStatus status = WorldStatus::Playing;
    std::uint64_t hash = 0;
    std::uint64_t steps = 0;
    int deaths = 0;
    int enemiesKilled = 0;
    std::vector<std::uint64_t> hashEvery100;
};

RunResult play(const Replay& replay) {
    World world(makeTestLevel(), test::shippedWeapons(), replay.seed);
    RunResult result;
    for (const InputFrame& input : replay.frames) {
        world.step(input);
        if (world.stepCount() % 100 == 0) result.hashEvery100.push_back(world.stateHash());
        for (const GameEvent& event : world.events()) result.enemiesKilled += event.kind == EventKind::EnemyKilled ? 1 : 0;
        if (world.status() == WorldStatus::Complete) break;
    }
    result.status = world.status();
    result.hash = world.stateHash();
    result.steps = world.stepCount();
    result.deaths = world.deaths();
    return result;
}

TEST(Determinism, TheScriptedDemoPlaysTheTestLevelToTheExit) {
    const RunResult run = play(makeTestLevelDemo());
    EXPECT_EQ(run.status, WorldStatus::Complete);
    EXPECT_EQ(run.enemiesKilled, static_cast<int>(makeTestLevel().enemies.size())) << "every guard beaten";
    EXPECT_EQ(run.deaths, 0) << "a careful player finishes without dying";
}

TEST(Determinism, TwoRunsOfTheSameInputsGiveTheSameHashAtEveryPoint) {
    const RunResult first = play(makeTestLevelDemo());
    const RunResult second = play(makeTestLevelDemo());
    EXPECT_EQ(first.hash, second.hash);
    EXPECT_EQ(first.steps, second.steps);
    EXPECT_EQ(first.hashEvery100, second.hashEvery100);
}

TEST(Determinism, ChangingOneInputOrTheSeedChangesTheHash) {
    const Replay demo = makeTestLevelDemo();
    const RunResult reference = play(demo);

    // The first shot at the first guard goes up instead: he dies later, elsewhere.
    Replay oneAimChanged = demo;
    const auto firstShot = std::find_if(demo.frames.begin(), demo.frames.end(), [](const InputFrame& f) { return f.held(Button::Fire); });
    ASSERT_NE(firstShot, demo.frames.end());
    oneAimChanged.frames[static_cast<std::size_t>(firstShot - demo.frames.begin())].aim = {0.0f, 1.0f};
    EXPECT_NE(play(oneAimChanged).hash, reference.hash);

    // One step crouched while walking: slower, so everything after happens elsewhere.
    Replay oneButtonChanged = demo;
    oneButtonChanged.frames[10].press(Button::Crouch);
    EXPECT_NE(play(oneButtonChanged).hash, reference.hash);

    Replay otherSeed = demo;
    otherSeed.seed += 1;
    EXPECT_NE(play(otherSeed).hash, reference.hash);
}

TEST(Determinism, FramePacingDoesNotChangeTheOutcome) {
    // The renderer runs as many steps per frame as the clock says; the steps consume
    // the input stream in order, so a jittery frame rate gives the same game.
    const Replay demo = makeTestLevelDemo();
    const RunResult reference = play(demo);
    World world(makeTestLevel(), test::shippedWeapons(), demo.seed);
    FixedStepClock clock;
    Pcg32 jitter(1234);
    std::size_t next = 0;
    int frames = 0;
    while (next < demo.frames.size() && world.status() == WorldStatus::Playing) {
        const double frameSeconds = 0.004 + 0.05 * static_cast<double>(jitter.nextUnit()); // 18 to 250 fps
        const StepPlan plan = clock.advance(frameSeconds);
        for (int i = 0; i < plan.steps && next < demo.frames.size() && world.status() == WorldStatus::Playing; ++i)
            world.step(demo.frames[next++]);
        ++frames;
    }
    EXPECT_EQ(world.stateHash(), reference.hash);
    EXPECT_NE(static_cast<std::uint64_t>(frames), reference.steps) << "the pacing really differed";
}

TEST(Determinism, TheReplayFileReproducesTheRunExactly) {
    const Replay demo = makeTestLevelDemo();
    const Replay reread = parseReplay(formatReplay(demo), "memory");
    EXPECT_EQ(play(reread).hash, play(demo).hash);
}

TEST(Determinism, TheBundledDemoFileIsTheScriptedDemo) {
    // assets/data/demos/test_level.replay is what --replay plays by default; it must
    // stay in step with makeTestLevelDemo (regenerate it with formatReplay if not).
    std::ifstream file(SW_TEST_LEVEL_DEMO, std::ios::binary);
    ASSERT_TRUE(file) << SW_TEST_LEVEL_DEMO;
    std::ostringstream text;
    text << file.rdbuf();
    const Replay bundled = parseReplay(text.str(), SW_TEST_LEVEL_DEMO);
    const Replay scripted = makeTestLevelDemo();
    EXPECT_EQ(bundled.seed, scripted.seed);
    EXPECT_EQ(bundled.levelId, scripted.levelId);
    EXPECT_EQ(bundled.frames, scripted.frames);
}

} // namespace
} // namespace sw::game
