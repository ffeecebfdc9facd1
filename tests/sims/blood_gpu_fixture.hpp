#pragma once
// A validated Vulkan context per test: any validation message (synchronization included) fails it.
#include "blood_gpu.hpp"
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

} // namespace sw::sims::testing
