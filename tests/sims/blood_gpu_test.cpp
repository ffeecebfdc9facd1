// The blood field on the GPU: exact mass, positivity, determinism, the CPU models, and
// active tiles. Step counts are sized for lavapipe; swbench reports the 100k-step figure.
#include "blood_gpu_fixture.hpp"
#include "blood_scenes.hpp"
#include "blood_scheme.hpp"
#include "field_stats.hpp"
#include "fixed_point.hpp"

#include "commands.hpp"

#include <algorithm>
#include <limits>

using namespace sw::sims;
using sw::sims::testing::BloodGpuTest;
using sw::sims::testing::fixedOnCpu;
using sw::sims::testing::fixedOnGpu;
using sw::sims::testing::quantised;

namespace {

TEST_F(BloodGpuTest, FixedPointMassIsExactAfterManySteps) {
    const BloodSurface surface = scenes::noisySurface(64, 64, 1.5f);
    GpuBlood blood(*context, surface, BloodStorage::Fixed32);
    blood.setAmounts(scenes::blob(surface, 0.25, 1.0));
    const std::vector<uint32_t> start = blood.fixedAmounts();
    const uint64_t before = totalSteps(start);
    BloodParams params;
    const BloodRun run = blood.advance(cflStep(params.speed), params, 50000);
    ASSERT_EQ(run.substeps, 50000u);
    const std::vector<uint32_t> end = blood.fixedAmounts();
    EXPECT_EQ(totalSteps(end), before);
    EXPECT_NE(end, start) << "the blood must have moved";
    EXPECT_LE(*std::max_element(end.begin(), end.end()), before) << "no texel above the total: nothing wrapped";
}

} // namespace

namespace {

TEST_F(BloodGpuTest, TwoRunsAreBitIdentical) {
    const BloodSurface surface = scenes::noisySurface(80, 72, 2.0f, 7);
    const auto start = scenes::blob(surface, 0.3, 0.8);
    BloodParams params;
    params.threshold = 0.05;
    const auto first = fixedOnGpu(*context, surface, start, params, 1.0 / 60, 300);
    const auto second = fixedOnGpu(*context, surface, start, params, 1.0 / 60, 300);
    EXPECT_EQ(first, second);
    EXPECT_NE(first, quantised(start));
}

TEST_F(BloodGpuTest, FixedPointMatchesTheCpuModelBitForBit) {
    // The CPU runs every texel, the GPU only the active tiles: equal fields also show
    // that skipping idle tiles changes nothing. 70x50 has partial tiles at two edges.
    const BloodSurface surface = scenes::noisySurface(70, 50, 1.2f, 3);
    const auto start = scenes::blob(surface, 0.15, 1.0);
    for (const BloodRounding rounding : {BloodRounding::Hashed, BloodRounding::Nearest}) {
        BloodParams params;
        params.threshold = 0.02;
        params.gravityX = 0.4f;
        params.rounding = rounding;
        EXPECT_EQ(fixedOnGpu(*context, surface, start, params, 1.0 / 60, 400),
                  fixedOnCpu(surface, start, params, 1.0 / 60, 400))
            << roundingName(rounding);
    }
}

TEST_F(BloodGpuTest, FixedPointMatchesTheDoubleReferenceWhereTheThresholdDoesNotAct) {
    const BloodSurface surface = scenes::noisySurface(64, 64, 1.0f, 5);
    const auto start = scenes::blob(surface, 0.3, 1.0);
    BloodParams params; // threshold 0: every wet texel moves
    std::vector<double> reference = start;
    const double dt = cflStep(params.speed);
    for (int i = 0; i < 1000; ++i) advanceReference(reference, surface, params, dt);
    const double l1 = relativeL1(toUnits(fixedOnGpu(*context, surface, start, params, dt, 1000)), reference);
    RecordProperty("relative_l1_fixed_vs_double", std::to_string(l1));
    EXPECT_LE(l1, 1e-5);
    EXPECT_GT(relativeL1(start, reference), 1e-2) << "the comparison is only worth something if the blood moved";
}

TEST_F(BloodGpuTest, Fp32StorageStaysNearTheReferenceAndPositive) {
    const BloodSurface surface = scenes::noisySurface(64, 64, 1.0f, 5);
    const auto start = scenes::blob(surface, 0.3, 1.0);
    BloodParams params;
    std::vector<double> reference = start;
    const double dt = cflStep(params.speed);
    for (int i = 0; i < 1000; ++i) advanceReference(reference, surface, params, dt);
    GpuBlood blood(*context, surface, BloodStorage::Fp32);
    blood.setAmounts(start);
    blood.advance(dt, params, 1000);
    const auto amounts = blood.amountsInUnits();
    EXPECT_LE(relativeL1(amounts, reference), 1e-5);
    EXPECT_GE(minValue(amounts), 0.0);
}

TEST_F(BloodGpuTest, OnlyTilesNearMovingBloodAreDispatched) {
    const BloodSurface surface = scenes::noisySurface(256, 256, 0.2f);
    GpuBlood blood(*context, surface, BloodStorage::Fixed32);
    std::vector<double> start(surface.texels(), 0.0);
    start[size_t{128} * 256 + 136] = 1.0; // one drop in tile (8, 8)
    blood.setAmounts(start);
    BloodParams params;
    params.threshold = 0.3;
    blood.advance(cflStep(params.speed), params, 1);
    EXPECT_EQ(blood.activeTileCount(), 5u) << "the drop's tile and its four neighbours, of 256";
    // The drop spreads until every texel is below the threshold; then nothing is dispatched.
    blood.advance(cflStep(params.speed), params, 400);
    const auto end = blood.fixedAmounts();
    EXPECT_EQ(totalSteps(end), toFixed(1.0));
    blood.advance(cflStep(params.speed), params, 1);
    EXPECT_EQ(blood.activeTileCount(), 0u);
    EXPECT_EQ(blood.fixedAmounts(), end) << "an idle field stays as it is: the trail";
}

} // namespace

namespace {

uint64_t sumOf(const std::vector<uint32_t>& steps) {
    uint64_t sum = 0;
    for (uint32_t s : steps) sum += s;
    return sum;
}

TEST_F(BloodGpuTest, DryingMovesWetBloodIntoTheStainExactlyAndMatchesTheCpu) {
    const BloodSurface surface = scenes::noisySurface(48, 40, 1.2f, 11);
    const auto start = scenes::blob(surface, 0.2, 1.0);
    BloodParams params;
    params.threshold = 0.05;
    params.dryRate = 1.5;
    const double dt = 1.0 / 60;
    GpuBlood blood(*context, surface, BloodStorage::Fixed32);
    blood.setAmounts(start);
    blood.advance(dt, params, 120);

    std::vector<uint32_t> wet = quantised(start), stains(wet.size(), 0);
    const uint32_t fraction = dryFraction32(params.dryRate, dt);
    ASSERT_GT(fraction, 0u);
    uint32_t substep = 0;
    for (int i = 0; i < 120; ++i) {
        advanceFixed(wet, surface, params, dt, substep);
        dryFixed(wet, stains, fraction);
    }
    EXPECT_EQ(blood.fixedAmounts(), wet);
    EXPECT_EQ(blood.fixedStains(), stains);
    EXPECT_EQ(sumOf(wet) + sumOf(stains), sumOf(quantised(start))) << "wet + stain is the blood that was there";
    EXPECT_GT(sumOf(stains), sumOf(wet) / 4) << "two seconds at 1.5/s dry most of it";
}

TEST_F(BloodGpuTest, DryingEndsAndLeavesOnlyTheStain) {
    const BloodSurface surface = scenes::noisySurface(64, 64, 1.0f, 13);
    const auto start = scenes::blob(surface, 0.15, 0.6);
    BloodParams params;
    params.threshold = 0.05;
    params.dryRate = 6.0;
    GpuBlood blood(*context, surface, BloodStorage::Fixed32);
    blood.setAmounts(start);
    blood.advance(1.0 / 60, params, 600);
    const auto wet = blood.fixedAmounts();
    EXPECT_EQ(sumOf(wet), 0u) << "every texel dried out (the dry-out rule ends the exponential)";
    EXPECT_EQ(sumOf(blood.fixedStains()), sumOf(quantised(start)));
    EXPECT_EQ(blood.activeTileCount(), 0u) << "nothing is dispatched once the field is dry";
    // The display shows stain, and no wet film, where the blood was.
    const auto display = blood.displayTexels();
    const auto stains = blood.fixedStains();
    for (size_t i = 0; i < display.size(); ++i) {
        EXPECT_EQ(display[i] & 0xffu, 0u);
        const bool shown = ((display[i] >> 8) & 0xffu) > 0;
        if (stains[i] > toFixed(1e-4)) {
            EXPECT_TRUE(shown) << "texel " << i; // thinner ones round to 0 in 8 bits
        }
        if (shown) {
            EXPECT_GT(stains[i], 0u) << "texel " << i;
        }
    }
}

// A field whose blood stopped moving sleeps; a drying pass every few seconds, over the
// whole interval at once, still dries it out, and the activity readback says when
// nothing wet is left, so the sleeper can stop waking up.
TEST_F(BloodGpuTest, AStoppedFieldDriesInLongPassesUntilTheReadbackSaysNothingIsWet) {
    const BloodSurface surface = scenes::noisySurface(64, 64, 1.0f, 5);
    const auto start = scenes::blob(surface, 0.2, 0.8);
    BloodParams params;
    params.gravityX = params.gravityY = 0.0f; // nothing runs: only drying changes the field
    params.dryRate = 0.5;
    GpuBlood blood(*context, surface, BloodStorage::Fixed32);
    blood.setAmounts(start);
    std::vector<uint32_t> wetTiles;
    for (int pass = 0; pass < 40 && (wetTiles.empty() || wetTiles.back() > 0); ++pass) {
        sw::vk::OneShotCommands commands(context->device());
        commands.run([&](VkCommandBuffer cmd) {
            blood.recordDryingFrame(cmd, 2.0, params);
            blood.recordActivity(cmd, 0);
        });
        wetTiles.push_back(blood.activityAt(0).wetTiles);
    }
    ASSERT_GE(wetTiles.size(), 2u);
    EXPECT_GT(wetTiles.front(), 0u) << "the first pass found the blob's tiles wet";
    EXPECT_EQ(wetTiles.back(), 0u) << "the field dried out within 80 s at 0.5/s";
    EXPECT_TRUE(std::is_sorted(wetTiles.rbegin(), wetTiles.rend())) << "fewer tiles wet, pass after pass";
    EXPECT_EQ(sumOf(blood.fixedAmounts()), 0u);
    EXPECT_EQ(sumOf(blood.fixedStains()), sumOf(quantised(start))) << "every unit dried into the stain";
}

TEST_F(BloodGpuTest, ANegativeOrNonFiniteDryingRateIsRefused) {
    GpuBlood blood(*context, BloodSurface(16, 16), BloodStorage::Fixed32);
    BloodParams params;
    params.dryRate = -1.0;
    EXPECT_THROW(blood.advance(1.0 / 60, params), std::invalid_argument);
    params.dryRate = std::numeric_limits<double>::infinity();
    EXPECT_THROW(blood.advance(1.0 / 60, params), std::invalid_argument);
}

} // namespace

namespace {

TEST_F(BloodGpuTest, Fp16StorageHalvesTheFieldAndStaysNearTheReference) {
    if (!context->device().supportsStorage16Bit()) GTEST_SKIP() << "the device has no 16-bit storage";
    const BloodSurface surface = scenes::noisySurface(64, 64, 1.0f, 21);
    const auto start = scenes::blob(surface, 0.25, 1.0);
    BloodParams params;
    GpuBlood blood(*context, surface, BloodStorage::Fp16);
    blood.setAmounts(start);
    const auto stored = blood.amountsInUnits(); // rounded to half floats
    double before = 0.0;
    for (double units : stored) before += units;
    blood.advance(1.0 / 60, params, 200);
    const auto end = blood.amountsInUnits();
    double after = 0.0, lowest = 0.0;
    for (double units : end) {
        after += units;
        lowest = std::min(lowest, units);
    }
    std::vector<double> reference = stored;
    for (int i = 0; i < 200; ++i) advanceReference(reference, surface, params, 1.0 / 60);
    EXPECT_GE(lowest, 0.0);
    EXPECT_LT(std::abs(after - before) / before, 1e-2) << "half floats round every sum: drift, but bounded";
    EXPECT_LT(relativeL1(end, reference), 1e-2);
    EXPECT_NE(end, stored) << "the blood moved";
    EXPECT_THROW((void)blood.fixedAmounts(), std::logic_error);
}

} // namespace
