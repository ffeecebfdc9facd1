#pragma once
// Test names for suites run once per tier: "ps11", "ps20", "ps30" (gtest names allow no '.').
#include "sw/tiers/tier.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

namespace sw::render::test {

inline std::string tierTestName(const ::testing::TestParamInfo<tiers::Tier>& param) {
    std::string name(tiers::tierName(param.param));
    name.erase(std::remove(name.begin(), name.end(), '.'), name.end());
    return name;
}

} // namespace sw::render::test
