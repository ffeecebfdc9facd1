// The CPU models of the blood step: time-step planning, and the double reference's
// own conservation and positivity (the GPU tests compare against it).
#include "blood_scenes.hpp"
#include "blood_scheme.hpp"
#include "field_stats.hpp"
#include "fixed_point.hpp"
#include "half_float.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

using namespace sw::sims;

namespace {

TEST(BloodSubsteps, AnyFrameTimeBecomesCflSafeSubsteps) {
    const double speed = 60.0;
    const double cfl = cflStep(speed);
    EXPECT_EQ(planSubsteps(cfl, speed).count, 1u);
    EXPECT_EQ(planSubsteps(10 * cfl, speed).count, 10u);
    EXPECT_EQ(planSubsteps(10.5 * cfl, speed).count, 11u);
    EXPECT_EQ(planSubsteps(0.1 * cfl, speed).count, 1u);
    for (double dt : {1e-4, 1.0 / 144, 1.0 / 30, 0.25}) {
        const SubstepPlan plan = planSubsteps(dt, speed);
        EXPECT_LE(plan.speedTimesDt, kMaxCourantPerAxis) << dt;
        EXPECT_NEAR(plan.substep * plan.count, dt, 1e-15) << dt;
    }
}

TEST(BloodSubsteps, BadTimeStepsDoNothingAndHitchesAreCapped) {
    for (double dt : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()})
        EXPECT_EQ(planSubsteps(dt, 60.0).count, 0u) << dt;
    const SubstepPlan hitch = planSubsteps(3600.0, 60.0);
    EXPECT_EQ(hitch.count, kMaxSubsteps);
    EXPECT_LE(hitch.speedTimesDt, kMaxCourantPerAxis);
}

TEST(BloodReference, ConservesMassAndStaysPositiveOnANoisyNormalMap) {
    const BloodSurface surface = scenes::noisySurface(48, 40, 1.5f);
    std::vector<double> amounts = scenes::blob(surface, 0.2, 1.0);
    const double before = totalMass(amounts);
    BloodParams params;
    for (int i = 0; i < 300; ++i) advanceReference(amounts, surface, params, cflStep(params.speed));
    EXPECT_NEAR(totalMass(amounts), before, 1e-12 * before);
    EXPECT_GE(minValue(amounts), 0.0);
    EXPECT_LE(*std::max_element(amounts.begin(), amounts.end()), before);
    EXPECT_GT(relativeL1(amounts, scenes::blob(surface, 0.2, 1.0)), 0.01) << "the blood must have moved";
}

TEST(BloodReference, BelowTheThresholdBloodStays) {
    const BloodSurface surface = scenes::noisySurface(32, 32, 0.3f);
    const std::vector<double> start = scenes::blob(surface, 0.1, 0.2);
    std::vector<double> amounts = start;
    BloodParams params;
    params.threshold = 0.25;
    for (int i = 0; i < 20; ++i) advanceReference(amounts, surface, params, cflStep(params.speed));
    EXPECT_EQ(amounts, start);
}

TEST(BloodFixedCpu, ConservesEveryStep) {
    const BloodSurface surface = scenes::noisySurface(40, 40, 2.0f);
    std::vector<double> units = scenes::blob(surface, 0.3, 1.0);
    std::vector<uint32_t> steps(units.size());
    std::transform(units.begin(), units.end(), steps.begin(), toFixed);
    const uint64_t before = totalSteps(steps);
    BloodParams params;
    params.gravityY = -3.0f;
    uint32_t substep = 0;
    for (int i = 0; i < 500; ++i) {
        advanceFixed(steps, surface, params, cflStep(params.speed), substep);
        ASSERT_EQ(totalSteps(steps), before) << "step " << i;
    }
    EXPECT_LE(*std::max_element(steps.begin(), steps.end()), before);
}

// `steps` CFL substeps of the fixed mirror from `start` (quantised), in `rounding`.
std::vector<double> runFixedCpu(const BloodSurface& surface, const std::vector<double>& start, BloodParams params,
                                BloodRounding rounding, int steps, uint32_t firstSubstep = 0) {
    params.rounding = rounding;
    std::vector<uint32_t> amounts(start.size());
    std::transform(start.begin(), start.end(), amounts.begin(), toFixed);
    uint32_t substep = firstSubstep;
    for (int i = 0; i < steps; ++i) advanceFixed(amounts, surface, params, cflStep(params.speed), substep);
    EXPECT_EQ(substep, firstSubstep + static_cast<uint32_t>(steps)) << "one substep per CFL step";
    return toUnits(amounts);
}

std::string scientific(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", value);
    return text;
}

std::vector<double> runReference(const BloodSurface& surface, std::vector<double> amounts, const BloodParams& params,
                                 int steps) {
    for (int i = 0; i < steps; ++i) advanceReference(amounts, surface, params, cflStep(params.speed));
    return amounts;
}

TEST(BloodFixedCpu, NearAFullTexelTheFieldStaysARoundingFromTheReference) {
    // 4,096 units run down into the bottom row's sinks, far past a texel's capacity of 128.
    // A hard cut (a full texel refuses a whole flux) made the one-step-apart fields take
    // different sides of it and drift 1e-2 apart; the cap at a quarter of the room left
    // is continuous, so they stay a rounding apart.
    const BloodSurface surface = scenes::noisySurface(64, 64, 1.0f);
    const std::vector<double> start = scenes::blob(surface, 0.25, 4.0);
    const BloodParams params;
    const int steps = 3000;
    const std::vector<double> reference = runReference(surface, start, params, steps);
    const double capacity = SW_BLOOD_TEXEL_CAPACITY / kFixedOne;
    EXPECT_GT(*std::max_element(reference.begin(), reference.end()), 0.9 * capacity) << "the cap must act";
    EXPECT_LE(*std::max_element(reference.begin(), reference.end()), capacity);
    const double l1 = relativeL1(runFixedCpu(surface, start, params, BloodRounding::Hashed, steps), reference);
    RecordProperty("relative_l1_near_capacity", scientific(l1));
    EXPECT_LE(l1, 1e-5);
}

TEST(BloodFixedCpu, HashedRoundingErrorsCancelWhereNearestOnesAddUp) {
    // A smooth flow rounds alike from texel to texel and substep to substep: rounded to
    // nearest, the errors add up with the step count; hashed, they cancel.
    const BloodSurface surface = scenes::noisySurface(64, 64, 1.0f, 5);
    const std::vector<double> start = scenes::blob(surface, 0.25, 1.0);
    const BloodParams params;
    const int steps = 8000;
    const std::vector<double> reference = runReference(surface, start, params, steps);
    const double nearest = relativeL1(runFixedCpu(surface, start, params, BloodRounding::Nearest, steps), reference);
    const double hashed = relativeL1(runFixedCpu(surface, start, params, BloodRounding::Hashed, steps), reference);
    RecordProperty("relative_l1_nearest", scientific(nearest));
    RecordProperty("relative_l1_hashed", scientific(hashed));
    EXPECT_LT(hashed, nearest / 2);
}

TEST(BloodFixedCpu, HashedRoundingIsDeterministicAndDrawsOnTheSubstep) {
    const BloodSurface surface = scenes::noisySurface(40, 40, 1.0f, 9);
    const std::vector<double> start = scenes::blob(surface, 0.3, 1.0);
    const BloodParams params;
    const auto first = runFixedCpu(surface, start, params, BloodRounding::Hashed, 200);
    EXPECT_EQ(first, runFixedCpu(surface, start, params, BloodRounding::Hashed, 200)) << "the same bits on every run";
    EXPECT_NE(first, runFixedCpu(surface, start, params, BloodRounding::Hashed, 200, 1000)) << "the substep is an input";
    EXPECT_NE(first, runFixedCpu(surface, start, params, BloodRounding::Nearest, 200));
}

TEST(BloodFixedPoint, ConversionsRoundAndRejectNonsense) {
    EXPECT_EQ(toFixed(1.0), 1u << 24);
    EXPECT_EQ(toFixed(-1.0), 0u);
    EXPECT_EQ(toFixed(std::numeric_limits<double>::quiet_NaN()), 0u);
    EXPECT_LT(toFixed(1e9), SW_BLOOD_TEXEL_CAPACITY);
    EXPECT_EQ(thresholdSteps(0.0), 1u);
    EXPECT_DOUBLE_EQ(fromFixed(toFixed(0.375)), 0.375);
}

} // namespace

namespace {

TEST(BloodDrying, TheFixedMirrorConservesAndFollowsTheDoubleReference) {
    std::vector<double> reference{0.0, 1e-5, 0.3, 1.0, 7.5, 120.0};
    std::vector<double> referenceStains(reference.size(), 0.0);
    std::vector<uint32_t> wet(reference.size()), stains(reference.size(), 0);
    for (size_t i = 0; i < wet.size(); ++i) wet[i] = sw::sims::toFixed(reference[i]);
    uint64_t before = 0;
    for (uint32_t w : wet) before += w;
    const double rate = 0.8, dt = 1.0 / 60;
    const uint32_t fraction = sw::sims::dryFraction32(rate, dt);
    for (int frame = 0; frame < 300; ++frame) {
        sw::sims::dryFixed(wet, stains, fraction);
        sw::sims::dryReference(reference, referenceStains, -std::expm1(-rate * dt));
    }
    uint64_t after = 0;
    for (size_t i = 0; i < wet.size(); ++i) {
        after += uint64_t{wet[i]} + stains[i];
        EXPECT_NEAR(sw::sims::fromFixed(wet[i]), reference[i], 2e-5) << "texel " << i;
    }
    EXPECT_EQ(after, before);
    EXPECT_EQ(wet[1], 0u) << "a trace below the dry-out amount dries at once";
    EXPECT_NEAR(sw::sims::fromFixed(wet[3]), std::exp(-rate * 5.0), 2e-5) << "five seconds of exp(-rate t)";
}

TEST(BloodDrying, TheFractionIsZeroWhenDryingIsOffAndSaturatesNearOne) {
    EXPECT_EQ(sw::sims::dryFraction32(0.0, 1.0 / 60), 0u);
    EXPECT_EQ(sw::sims::dryFraction32(1.0, 0.0), 0u);
    EXPECT_EQ(sw::sims::dryFraction32(1.0, std::nan("")), 0u);
    EXPECT_EQ(sw::sims::dryFraction32(1e9, 1.0), 4294967040u);
}

} // namespace

namespace {

TEST(HalfFloat, RoundsToNearestEvenAndKeepsTheSpecialValues) {
    using sw::sims::floatToHalf;
    using sw::sims::halfToFloat;
    EXPECT_EQ(floatToHalf(1.0f), 0x3c00u);
    EXPECT_EQ(floatToHalf(-2.0f), 0xc000u);
    EXPECT_EQ(floatToHalf(65504.0f), 0x7bffu);
    EXPECT_EQ(floatToHalf(1e6f), 0x7c00u) << "too large: infinity";
    EXPECT_EQ(floatToHalf(1.0f + 1.0f / 2048.0f), 0x3c00u) << "a tie rounds to even";
    EXPECT_EQ(floatToHalf(1.0f + 3.0f / 2048.0f), 0x3c02u) << "a tie rounds to even";
    EXPECT_EQ(floatToHalf(std::ldexp(1.0f, -24)), 0x0001u) << "the smallest subnormal";
    EXPECT_EQ(floatToHalf(std::ldexp(1.0f, -26)), 0x0000u);
    EXPECT_TRUE(std::isnan(halfToFloat(floatToHalf(std::nanf("")))));
    for (uint32_t bits = 0; bits < 0x7c00u; ++bits) // every finite non-negative half survives the round trip
        ASSERT_EQ(floatToHalf(halfToFloat(static_cast<uint16_t>(bits))), bits) << bits;
}

} // namespace
