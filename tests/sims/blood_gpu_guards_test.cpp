// The blood field under abuse: huge time steps, huge gravity, NaN / Inf / denormal
// inputs. Each test checks exact mass and says what happens to the bad input.
#include "blood_gpu_fixture.hpp"
#include "blood_scenes.hpp"
#include "blood_scheme.hpp"
#include "field_stats.hpp"
#include "fixed_point.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

using namespace sw::sims;
using sw::sims::testing::BloodGpuTest;
using sw::sims::testing::fixedOnCpu;
using sw::sims::testing::fixedOnGpu;
using sw::sims::testing::quantised;

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

void expectSaneFixedField(const std::vector<uint32_t>& field, uint64_t expectedSteps) {
    EXPECT_EQ(totalSteps(field), expectedSteps) << "mass must be exact";
    EXPECT_LE(*std::max_element(field.begin(), field.end()), expectedSteps) << "a texel above the total means a wrap-around";
}

TEST_F(BloodGpuTest, TimeStepAtTenTimesTheCflLimitIsTenSubsteps) {
    const BloodSurface surface = scenes::noisySurface(48, 48, 1.5f, 11);
    const auto start = scenes::blob(surface, 0.3, 1.0);
    BloodParams params;
    const double cfl = cflStep(params.speed);
    GpuBlood oneBigStep(*context, surface, BloodStorage::Fixed32);
    oneBigStep.setAmounts(start);
    EXPECT_EQ(oneBigStep.advance(10 * cfl, params, 20).substeps, 200u);
    GpuBlood manySmallSteps(*context, surface, BloodStorage::Fixed32);
    manySmallSteps.setAmounts(start);
    manySmallSteps.advance(cfl, params, 200);
    const auto big = oneBigStep.fixedAmounts();
    expectSaneFixedField(big, totalSteps(quantised(start)));
    EXPECT_EQ(big, manySmallSteps.fixedAmounts()) << "any frame time, same physics";
}

TEST_F(BloodGpuTest, HundredfoldGravityStaysExactAndBounded) {
    const BloodSurface surface = scenes::noisySurface(48, 48, 1.0f, 13);
    const auto start = scenes::blob(surface, 0.4, 1.0);
    BloodParams params;
    params.gravityX = 30.0f;
    params.gravityY = -100.0f;
    GpuBlood blood(*context, surface, BloodStorage::Fixed32);
    blood.setAmounts(start);
    blood.advance(1.0 / 60, params, 200);
    const auto field = blood.fixedAmounts();
    expectSaneFixedField(field, totalSteps(quantised(start)));
    // The clamp saturates the direction: everything runs into the corner at x = max, y = 0.
    double corner = 0.0;
    for (uint32_t y = 0; y < 4; ++y)
        for (uint32_t x = 44; x < 48; ++x) corner += fromFixed(field[size_t{y} * 48 + x]);
    EXPECT_GT(corner, 0.5 * totalMass(start));
}

TEST_F(BloodGpuTest, TexelsFilledToTheCapacityNeverWrap) {
    // 60 units in each of 512 texels pour into the bottom row's sinks: far more than a
    // texel holds (128 units). Inflows are capped at a quarter of the room left, so the
    // fullest texels stop at the capacity, mass stays exact, and nothing wraps.
    const BloodSurface surface = scenes::noisySurface(32, 32, 1.0f, 23);
    const auto start = scenes::blob(surface, 0.5, 60.0);
    const BloodParams params;
    const auto field = fixedOnGpu(*context, surface, start, params, 1.0 / 60, 300);
    expectSaneFixedField(field, totalSteps(quantised(start)));
    const uint32_t fullest = *std::max_element(field.begin(), field.end());
    EXPECT_LE(fullest, SW_BLOOD_TEXEL_CAPACITY);
    EXPECT_GT(fullest, SW_BLOOD_TEXEL_CAPACITY / 10 * 9) << "the test must fill texels to near the capacity";
    EXPECT_EQ(field, fixedOnCpu(surface, start, params, 1.0 / 60, 300));
}

TEST_F(BloodGpuTest, NaNAndInfInTheNormalMapStopOnlyThoseTexels) {
    // Contained by cleaning: a texel whose N + G is not finite sends nothing (it keeps
    // its blood, and may still receive); amounts are integers and cannot hold a NaN.
    BloodSurface surface = scenes::noisySurface(48, 48, 1.0f, 17);
    const size_t nanTexel = size_t{24} * 48 + 20, infTexel = size_t{26} * 48 + 28;
    surface.normals[2 * nanTexel] = kNaN;
    surface.normals[2 * infTexel + 1] = -kInf;
    const auto start = scenes::blob(surface, 0.4, 1.0);
    const BloodParams params;
    const auto field = fixedOnGpu(*context, surface, start, params, 1.0 / 60, 100);
    expectSaneFixedField(field, totalSteps(quantised(start)));
    EXPECT_GE(field[nanTexel], toFixed(1.0)) << "the NaN texel sends nothing";
    EXPECT_GE(field[infTexel], toFixed(1.0)) << "the Inf texel sends nothing";
    EXPECT_EQ(field, fixedOnCpu(surface, start, params, 1.0 / 60, 100));

    GpuBlood floats(*context, surface, BloodStorage::Fp32);
    floats.setAmounts(start);
    floats.advance(1.0 / 60, params, 100);
    const auto amounts = floats.amountsInUnits();
    EXPECT_TRUE(std::all_of(amounts.begin(), amounts.end(), [](double a) { return std::isfinite(a) && a >= 0.0; }));
}

TEST_F(BloodGpuTest, NaNOrInfGravityStopsTheWholeField) {
    const BloodSurface surface = scenes::noisySurface(32, 32, 1.0f, 19);
    const auto start = scenes::blob(surface, 0.4, 1.0);
    for (float bad : {kNaN, kInf, -kInf}) {
        BloodParams params;
        params.gravityY = bad;
        GpuBlood blood(*context, surface, BloodStorage::Fixed32);
        blood.setAmounts(start);
        blood.advance(1.0 / 60, params, 20);
        EXPECT_EQ(blood.fixedAmounts(), quantised(start)) << bad;
    }
}

TEST_F(BloodGpuTest, DenormalInputsBehaveAsZero) {
    // Denormal normals give fractions far below one fixed step: the same field as zero
    // normals, whether or not the device flushes denormals. Denormal fp32 amounts stay
    // finite and non-negative.
    const float denormal = std::numeric_limits<float>::denorm_min() * 1000.0f;
    BloodSurface flat(32, 32);
    BloodSurface tiny(32, 32);
    std::fill(tiny.normals.begin(), tiny.normals.end(), denormal);
    auto start = scenes::blob(flat, 0.3, 1.0);
    BloodParams params;
    params.gravityY = denormal;
    GpuBlood a(*context, flat, BloodStorage::Fixed32), b(*context, tiny, BloodStorage::Fixed32);
    a.setAmounts(start);
    b.setAmounts(start);
    a.advance(1.0 / 60, params, 50);
    b.advance(1.0 / 60, params, 50);
    EXPECT_EQ(a.fixedAmounts(), b.fixedAmounts());

    const BloodSurface noisy = scenes::noisySurface(32, 32, 1.0f, 23);
    std::vector<float> tinyAmounts(noisy.texels(), denormal);
    GpuBlood floats(*context, noisy, BloodStorage::Fp32);
    floats.setFp32Amounts(tinyAmounts);
    floats.advance(1.0 / 60, BloodParams{}, 50);
    const auto amounts = floats.amountsInUnits();
    EXPECT_TRUE(std::all_of(amounts.begin(), amounts.end(), [](double v) { return std::isfinite(v) && v >= 0.0; }));
    EXPECT_LE(totalMass(amounts), totalMass(tinyAmounts) * (1.0 + 1e-6));
}

TEST_F(BloodGpuTest, Fp32NeverGoesNegativeOnANoisyNormalMap) {
    const BloodSurface surface = scenes::noisySurface(48, 48, 3.0f, 29);
    GpuBlood blood(*context, surface, BloodStorage::Fp32);
    blood.setAmounts(scenes::blob(surface, 0.5, 1.0));
    blood.advance(1.0 / 30, BloodParams{}, 300);
    EXPECT_GE(minValue(blood.amountsInUnits()), 0.0);
}

} // namespace
