#pragma once
// A validated Vulkan context per test: any validation message (synchronization included) fails it.
#include "blood_gpu.hpp"
#include "blood_scheme.hpp"
#include "fixed_point.hpp"

#include "context.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

namespace sw::sims::testing {

class BloodGpuTest : public ::testing::Test {
protected:
    void SetUp() override {
        vk::ContextOptions options;
        options.validation = true;
        context = std::make_unique<vk::Context>(options);
    }
    void TearDown() override { EXPECT_EQ(context->validationMessages(), 0); }

    std::unique_ptr<vk::Context> context;
};

inline std::vector<uint32_t> quantised(const std::vector<double>& units) {
    std::vector<uint32_t> steps(units.size());
    std::transform(units.begin(), units.end(), steps.begin(), toFixed);
    return steps;
}

// `frames` frames of `dt` from `start` (quantised) in the fixed-point CPU mirror, its
// substeps counted from 0 as a new GPU field counts them.
inline std::vector<uint32_t> fixedOnCpu(const BloodSurface& surface, const std::vector<double>& start,
                                        const BloodParams& params, double dt, uint32_t frames) {
    std::vector<uint32_t> amounts = quantised(start);
    uint32_t substep = 0;
    for (uint32_t i = 0; i < frames; ++i) advanceFixed(amounts, surface, params, dt, substep);
    return amounts;
}

// The same on the GPU, in a new fixed-point field.
inline std::vector<uint32_t> fixedOnGpu(vk::Context& context, const BloodSurface& surface, const std::vector<double>& start,
                                        const BloodParams& params, double dt, uint32_t frames) {
    GpuBlood blood(context, surface, BloodStorage::Fixed32);
    blood.setAmounts(start);
    blood.advance(dt, params, frames);
    return blood.fixedAmounts();
}

} // namespace sw::sims::testing
