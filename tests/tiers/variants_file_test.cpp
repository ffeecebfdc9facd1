#include "variants_file.hpp"

#include <gtest/gtest.h>

namespace sw::tierc {
namespace {

TEST(VariantsFile, ParsesLinesCommentsAndDefines) {
    const auto variants = parseVariants("# header\n\n"
                                        "lit.frag ps2.0,ps3.0 SHADOWS FOG=2  # trailing comment\n"
                                        "   sky.vert  ps1.1\n",
                                        "variants.txt");
    ASSERT_EQ(variants.size(), 2u);
    EXPECT_EQ(variants[0].shader, "lit.frag");
    EXPECT_EQ(variants[0].lineNumber, 3);
    ASSERT_EQ(variants[0].tiers.size(), 2u);
    EXPECT_EQ(variants[0].tiers[1], tiers::Tier::PS30);
    ASSERT_EQ(variants[0].defines.size(), 2u);
    EXPECT_EQ(variants[0].defines[0].name, "SHADOWS");
    EXPECT_EQ(variants[0].defines[0].value, "");
    EXPECT_EQ(variants[0].defines[1].value, "2");
    EXPECT_EQ(variants[1].tiers.front(), tiers::Tier::PS11);
}

TEST(VariantsFile, RejectsBadLinesNamingThem) {
    try {
        parseVariants("ok.frag ps2.0\nbad.frag ps9.9\n", "variants.txt");
        FAIL() << "accepted an unknown tier";
    } catch (const VariantsFileError& error) {
        EXPECT_STREQ(error.what(), "variants.txt:2: unknown tier 'ps9.9' (use ps1.1, ps2.0 or ps3.0)");
    }
    EXPECT_THROW(parseVariants("lonely.frag\n", "v"), VariantsFileError);
    EXPECT_THROW(parseVariants("x.frag ps2.0 =1\n", "v"), VariantsFileError);
}

} // namespace
} // namespace sw::tierc
