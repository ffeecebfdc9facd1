#include "sw/tiers/limits.hpp"
#include "sw/tiers/tier.hpp"

#include <gtest/gtest.h>

namespace sw::tiers {
namespace {

TEST(TierNames, RoundTrip) {
    for (Tier tier : kAllTiers) {
        EXPECT_EQ(parseTier(tierName(tier)), tier);
        EXPECT_EQ(parseTier(modelName(tier, Stage::Vertex)), tier) << "vs names select the same tier";
    }
    EXPECT_EQ(tierName(Tier::PS11), "ps1.1");
    EXPECT_EQ(tierName(Tier::PS20), "ps2.0");
    EXPECT_EQ(tierName(Tier::PS30), "ps3.0");
    EXPECT_EQ(modelName(Tier::PS20, Stage::Vertex), "vs2.0");
    EXPECT_EQ(modelName(Tier::PS30, Stage::Fragment), "ps3.0");
    EXPECT_FALSE(parseTier("ps4.0"));
    EXPECT_FALSE(parseTier(""));
    EXPECT_FALSE(parseTier("PS2.0"));
}

TEST(TierNames, Stages) {
    for (Stage stage : {Stage::Vertex, Stage::Fragment, Stage::Compute}) EXPECT_EQ(parseStage(stageName(stage)), stage);
    EXPECT_FALSE(parseStage("geom"));
}

TEST(Limits, ArticleTable) {
    // The article's baseline numbers, through the one table.
    EXPECT_EQ(limitsFor(Tier::PS11, Stage::Fragment).arithmeticSlots, 8u);
    EXPECT_EQ(limitsFor(Tier::PS11, Stage::Fragment).textureSlots, 4u);
    EXPECT_EQ(limitsFor(Tier::PS20, Stage::Fragment).arithmeticSlots, 64u);
    EXPECT_EQ(limitsFor(Tier::PS20, Stage::Fragment).textureSlots, 32u);
    EXPECT_EQ(limitsFor(Tier::PS11, Stage::Vertex).totalSlots, 128u);
    EXPECT_EQ(limitsFor(Tier::PS20, Stage::Vertex).totalSlots, 256u);
    for (Tier tier : kAllTiers) {
        EXPECT_EQ(limitsFor(tier, Stage::Fragment).tier, tier);
        EXPECT_EQ(limitsFor(tier, Stage::Vertex).stage, Stage::Vertex);
        EXPECT_EQ(limitsFor(tier, Stage::Compute).totalSlots, kUnlimited) << "compute has no D3D9 budget";
    }
}

} // namespace
} // namespace sw::tiers
