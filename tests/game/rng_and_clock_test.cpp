#include "sim/fixed_step.hpp"
#include "sim/rng.hpp"
#include "sim/state_hasher.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace sw::game {
namespace {

TEST(Rng, SameSeedSameSequenceDifferentSeedDifferentSequence) {
    Pcg32 a(42), b(42), c(43);
    int differences = 0;
    for (int i = 0; i < 100; ++i) {
        const auto va = a.nextU32();
        EXPECT_EQ(va, b.nextU32());
        if (va != c.nextU32()) ++differences;
    }
    EXPECT_GT(differences, 90);
}

TEST(Rng, MatchesThePcg32ReferenceOutput) {
    // pcg32-demo from the PCG reference (seed 42, stream 54) prints these first values.
    Pcg32 rng(42u, 54u);
    const std::vector<std::uint32_t> expected{0xa15c02b7, 0x7b47f409, 0xba1d3330, 0x83d2f293, 0xbfa4784b, 0xcbed606e};
    for (std::uint32_t value : expected) EXPECT_EQ(rng.nextU32(), value);
}

TEST(Rng, UnitAndBoundedValuesStayInRange) {
    Pcg32 rng(7);
    for (int i = 0; i < 10000; ++i) {
        const float unit = rng.nextUnit();
        ASSERT_GE(unit, 0.0f);
        ASSERT_LT(unit, 1.0f);
        ASSERT_LT(rng.nextBelow(6), 6u);
    }
}

TEST(StateHasher, FloatsHashByValueNotBySignOfZero) {
    StateHasher positive, negative, other;
    positive.addFloat(0.0f);
    negative.addFloat(-0.0f);
    other.addFloat(1e-30f);
    EXPECT_EQ(positive.value(), negative.value());
    EXPECT_NE(positive.value(), other.value());
}

TEST(FixedStepClock, RunsWholeStepsAndCarriesTheRemainderAsAlpha) {
    FixedStepClock clock;
    const double step = 1.0 / kStepsPerSecond;
    StepPlan plan = clock.advance(step * 2.5);
    EXPECT_EQ(plan.steps, 2);
    EXPECT_NEAR(plan.alpha, 0.5f, 1e-4f);
    plan = clock.advance(step * 0.75);
    EXPECT_EQ(plan.steps, 1);
    EXPECT_NEAR(plan.alpha, 0.25f, 1e-4f);
}

TEST(FixedStepClock, SameTotalStepsAtAnyFrameRate) {
    for (int framesPerSecond : {24, 30, 60, 144, 240}) {
        FixedStepClock clock;
        int steps = 0;
        for (int frame = 0; frame < framesPerSecond * 10; ++frame) steps += clock.advance(1.0 / framesPerSecond).steps;
        EXPECT_NEAR(steps, 600, 1) << framesPerSecond << " fps";
    }
}

TEST(FixedStepClock, ALongStallRunsAtMostTheCapAndDropsTheRest) {
    FixedStepClock clock(8);
    EXPECT_EQ(clock.advance(5.0).steps, 8);
    EXPECT_EQ(clock.advance(0.0).steps, 0); // the dropped time does not come back later
    EXPECT_EQ(clock.advance(-1.0).steps, 0);
}

TEST(FixedStep, SecondsRoundToNearestStep) {
    EXPECT_EQ(secondsToSteps(1.0f), kStepsPerSecond);
    EXPECT_EQ(secondsToSteps(0.1f), 6);
}

} // namespace
} // namespace sw::game
