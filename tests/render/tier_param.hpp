#pragma once
// Suites run once per tier: their test names ("ps11", "ps20", "ps30": gtest names allow
// no '.'), and their goldens, tests/goldens/<stem>_<tier>.png.
#include "image_compare.hpp"

#include "sw/tiers/tier.hpp"

#include <filesystem>

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

namespace sw::render::test {

inline std::string tierTestName(const ::testing::TestParamInfo<tiers::Tier>& param) {
    std::string name(tiers::tierName(param.param));
    name.erase(std::remove(name.begin(), name.end(), '.'), name.end());
    return name;
}

// Compared as compareWithGolden does; on failure the actual and difference images are
// written under the test output folder and the message says where.
inline ::testing::AssertionResult matchesTierGolden(const Rgba8Image& image, const std::string& stem, tiers::Tier tier) {
    const std::string name = stem + "_" + std::string(tiers::tierName(tier)) + ".png";
    const auto compare = compareWithGolden(image, std::filesystem::path(SW_SOURCE_DIR) / "tests" / "goldens" / name,
                                           std::filesystem::path(SW_TEST_OUTPUT_DIR) / "golden");
    if (compare.matches) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << compare.message;
}

} // namespace sw::render::test
