// The auto tier's perceptual error against NVIDIA's flip-evaluator: each case of
// tests/render/flip_cases (tools/quality/make_flip_cases.py) holds flip-evaluator's
// LDR-FLIP of an image pair; the C++ error must agree with it.
#include "perceptual_error.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

namespace {

const std::filesystem::path kCases = std::filesystem::path(SW_SOURCE_DIR) / "tests/render/flip_cases";

TEST(PerceptualError, AgreesWithFlipEvaluatorOnEveryCase) {
    std::ifstream file(kCases / "expected.json");
    ASSERT_TRUE(file) << kCases / "expected.json";
    const nlohmann::json expected = nlohmann::json::parse(file);
    ASSERT_GE(expected.size(), 4u);
    for (const auto& [name, values] : expected.items()) {
        const auto reference = sw::render::readPng(kCases / (name + "-reference.png"));
        const auto test = sw::render::readPng(kCases / (name + "-test.png"));
        const sw::render::PerceptualError error = sw::render::perceptualError(reference, test);
        EXPECT_NEAR(error.mean, values["mean"].get<double>(), 5e-4) << name;
        // The tail moves more than the mean where blue-yellow dominates (hue-shift: 0.0023),
        // the one filter whose two Gaussians are merged into one.
        EXPECT_NEAR(error.p95, values["p95"].get<double>(), 3e-3) << name;
    }
}

TEST(PerceptualError, IsZeroForIdenticalImagesAndGrowsWithTheDifference) {
    const auto reference = sw::render::readPng(kCases / "gradient-brighter-reference.png");
    EXPECT_EQ(sw::render::perceptualError(reference, reference).mean, 0.0);
    sw::render::Rgba8Image slightly = reference, more = reference;
    for (size_t i = 0; i < reference.pixels.size(); ++i)
        if (i % 4 != 3) {
            slightly.pixels[i] = uint8_t(std::min(255, reference.pixels[i] + 4));
            more.pixels[i] = uint8_t(std::min(255, reference.pixels[i] + 24));
        }
    const sw::render::PerceptualReference analysed(reference);
    const double small = analysed.compare(slightly).mean, large = analysed.compare(more).mean;
    EXPECT_GT(small, 0.0);
    EXPECT_GT(large, small);
}

TEST(PerceptualError, RefusesImagesOfDifferentSizes) {
    sw::render::Rgba8Image a{4, 4, std::vector<uint8_t>(64, 0)}, b{4, 2, std::vector<uint8_t>(32, 0)};
    EXPECT_THROW(sw::render::perceptualError(a, b), std::invalid_argument);
    sw::render::Rgba8Image short_{4, 4, std::vector<uint8_t>(10, 0)};
    EXPECT_THROW(sw::render::perceptualError(short_, a), std::invalid_argument);
}

} // namespace
