// The .cube reader: the tables Resolve, Photoshop and OCIO write load; every malformed
// file is refused naming the file, the line and the problem; sampling interpolates.
#include "cube_lut.hpp"
#include "grade_pass.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

namespace sw::render {
namespace {

std::string errorOf(const std::string& text) {
    try {
        parseCubeLut(text, "test.cube");
    } catch (const CubeLutError& error) {
        return error.what();
    }
    return "";
}

TEST(CubeLut, TheShippedTablesLoad) {
    const std::filesystem::path luts = std::filesystem::path(SW_SOURCE_DIR) / "assets" / "luts";
    const CubeLut warm = loadCubeLut(luts / "warm_contrast.cube");
    EXPECT_TRUE(warm.threeD);
    EXPECT_EQ(warm.size, 17u);
    EXPECT_EQ(warm.table.size(), 17u * 17u * 17u);
    EXPECT_EQ(warm.title, "warm contrast");
    const CubeLut identity = loadCubeLut(luts / "identity.cube");
    const Rgb grey = identity.sample({0.3f, 0.6f, 0.9f});
    EXPECT_NEAR(grey[0], 0.3f, 1e-6f);
    EXPECT_NEAR(grey[1], 0.6f, 1e-6f);
    EXPECT_NEAR(grey[2], 0.9f, 1e-6f);
}

TEST(CubeLut, OneDimensionalTablesAndDomainsAndOtherToolsKeywords) {
    const CubeLut lut = parseCubeLut("# Resolve\r\nTITLE \"half\"\r\nLUT_1D_SIZE 3\r\nLUT_1D_INPUT_RANGE 0 2\r\n"
                                     "LUT_IN_VIDEO_RANGE\r\n0 0 0\r\n0.25 0.5 1\r\n0.5 1 2\r\n",
                                     "test.cube");
    EXPECT_FALSE(lut.threeD);
    EXPECT_EQ(lut.domainMax[1], 2.0f);
    EXPECT_EQ(lut.ignored, (std::vector<std::string>{"LUT_IN_VIDEO_RANGE"}));
    const Rgb mid = lut.sample({1.0f, 1.0f, 0.5f}); // 1 is the domain's middle: the middle entry
    EXPECT_FLOAT_EQ(mid[0], 0.25f);
    EXPECT_FLOAT_EQ(mid[1], 0.5f);
    EXPECT_FLOAT_EQ(mid[2], 0.5f); // a quarter of the way: halfway from 0 to 1
    const Rgb clamped = lut.sample({-5.0f, 9.0f, 2.0f});
    EXPECT_FLOAT_EQ(clamped[0], 0.0f);
    EXPECT_FLOAT_EQ(clamped[1], 1.0f);
}

TEST(CubeLut, AThreeDimensionalTableInterpolatesTrilinearly) {
    // out = (r, g, b) with red fastest: the identity, so any point maps to itself.
    std::string text = "LUT_3D_SIZE 3\n";
    for (int b = 0; b < 3; ++b)
        for (int g = 0; g < 3; ++g)
            for (int r = 0; r < 3; ++r) text += std::to_string(r * 0.5) + " " + std::to_string(g * 0.5) + " " + std::to_string(b * 0.5) + "\n";
    const CubeLut lut = parseCubeLut(text, "test.cube");
    const Rgb p = lut.sample({0.1f, 0.7f, 0.95f});
    EXPECT_NEAR(p[0], 0.1f, 1e-5f);
    EXPECT_NEAR(p[1], 0.7f, 1e-5f);
    EXPECT_NEAR(p[2], 0.95f, 1e-5f);
}

TEST(CubeLut, MalformedFilesNameTheLineAndTheProblem) {
    EXPECT_NE(errorOf("").find("test.cube: no LUT_1D_SIZE or LUT_3D_SIZE"), std::string::npos);
    EXPECT_NE(errorOf("0 0 0\n").find("test.cube:1: a table entry before"), std::string::npos);
    EXPECT_NE(errorOf("LUT_3D_SIZE 1\n").find("test.cube:1: LUT_3D_SIZE must be one whole number from 2 to 256"),
              std::string::npos);
    EXPECT_NE(errorOf("LUT_3D_SIZE 4000\n").find("from 2 to 256"), std::string::npos) << "refused before allocating";
    EXPECT_NE(errorOf("LUT_1D_SIZE 99999999999\n").find("from 2 to 65536"), std::string::npos);
    EXPECT_NE(errorOf("LUT_3D_SIZE 17.5\n").find("whole number"), std::string::npos);
    EXPECT_NE(errorOf("LUT_1D_SIZE 2\n0 0\n").find("test.cube:2: expected 3 numbers, found 2"), std::string::npos);
    EXPECT_NE(errorOf("LUT_1D_SIZE 2\n0 0 nan\n1 1 1\n").find("test.cube:2: 'nan' is not a finite number"), std::string::npos);
    EXPECT_NE(errorOf("LUT_1D_SIZE 2\n0 0 0x1\n1 1 1\n").find("'0x1' is not a finite number"), std::string::npos);
    EXPECT_NE(errorOf("LUT_1D_SIZE 2\n0 0 0\n").find("test.cube:2: the table has 1 entries, the size gives 2"),
              std::string::npos);
    EXPECT_NE(errorOf("LUT_1D_SIZE 2\n0 0 0\n1 1 1\n1 1 1\n").find("test.cube:4: more than the 2 entries"), std::string::npos);
    EXPECT_NE(errorOf("LUT_1D_SIZE 2\nLUT_3D_SIZE 2\n").find("test.cube:2: a second table size"), std::string::npos);
    EXPECT_NE(errorOf("LUT_1D_SIZE 2\n0 0 0\nDOMAIN_MIN 0 0 0\n1 1 1\n").find("test.cube:3: 'DOMAIN_MIN' after the table"),
              std::string::npos);
    EXPECT_NE(errorOf("LUT_1D_SIZE 2\nDOMAIN_MIN 1 0 0\nDOMAIN_MAX 1 1 1\n0 0 0\n1 1 1\n").find("DOMAIN_MIN must be below"),
              std::string::npos);
    EXPECT_NE(errorOf("TITLE unquoted\nLUT_1D_SIZE 2\n0 0 0\n1 1 1\n").find("test.cube:1: TITLE wants"), std::string::npos);
    EXPECT_NE(errorOf("lut_1d_size 2\n").find("test.cube:1: 'lut_1d_size' is neither a keyword nor a number"),
              std::string::npos);
    EXPECT_NE(errorOf(std::string("LUT_1D_SIZE 2\n0 0 0\0\n", 22)).find("a NUL byte"), std::string::npos);
}

TEST(CubeLut, ADomainIsTheInputRange) {
    // Inputs over 0..2: the colour 1 reads the table's middle entry, which gradedLinear must
    // see too (white through this table comes out as its middle value, one half).
    const CubeLut lut = parseCubeLut("\xEF\xBB\xBFLUT_3D_INPUT_RANGE 0 2\nLUT_1D_SIZE 3\n0 0 0\n+0.5 0.5 0.5\n1 1 1\n", "test.cube");
    const Rgb white = gradedLinear(lut, {1.0f, 1.0f, 1.0f});
    EXPECT_NEAR(white[0], 0.21404f, 1e-4f) << "0.5 encoded is 0.214 of linear light";
    EXPECT_NE(errorOf("DOMAIN_MIN -3e38 0 0\nDOMAIN_MAX 3e38 1 1\nLUT_1D_SIZE 2\n0 0 0\n1 1 1\n").find("by a finite amount"),
              std::string::npos);
}

TEST(CubeLut, AMissingFileIsNamed) {
    try {
        loadCubeLut("/nonexistent/look.cube");
        FAIL();
    } catch (const CubeLutError& error) {
        EXPECT_NE(std::string(error.what()).find("/nonexistent/look.cube: cannot read the file"), std::string::npos);
    }
}

TEST(GradeCurves, TheIdentityIsExactAndAWarmTableWarmsTheGreys) {
    const std::filesystem::path luts = std::filesystem::path(SW_SOURCE_DIR) / "assets" / "luts";
    const GradeCurves identity = fitGradeCurves(loadCubeLut(luts / "identity.cube"));
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(identity.points[0][c], 0.0f, 1e-5f);
        EXPECT_NEAR(identity.points[1][c], 0.5f, 1e-3f) << "B(t) = t: the middle point halfway";
        EXPECT_NEAR(identity.points[2][c], 1.0f, 1e-5f);
    }
    const CubeLut warm = loadCubeLut(luts / "warm_contrast.cube");
    const GradeCurves curves = fitGradeCurves(warm);
    const auto at = [&](int c, float t) {
        return (1 - t) * (1 - t) * curves.points[0][c] + 2 * t * (1 - t) * curves.points[1][c] + t * t * curves.points[2][c];
    };
    EXPECT_GT(at(0, 0.5f), at(2, 0.5f)) << "a mid grey comes out warmer: more red than blue";
    // The fit follows the grey axis it was made from: closely on average, worst where the
    // table clips the warmed highlights (a kink no quadratic has).
    float worst = 0.0f, sum = 0.0f;
    int samples = 0;
    for (float t = 0.0f; t <= 1.0f; t += 1.0f / 64.0f) {
        const Rgb exact = gradedLinear(warm, {t, t, t});
        for (int c = 0; c < 3; ++c, ++samples) {
            worst = std::max(worst, std::abs(exact[c] - at(c, t)));
            sum += std::abs(exact[c] - at(c, t));
        }
    }
    EXPECT_LT(sum / static_cast<float>(samples), 0.02f);
    EXPECT_LT(worst, 0.075f);
}

} // namespace
} // namespace sw::render
