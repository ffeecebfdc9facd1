// Summaries of many frames' pass times: medians per pass in first-run order, a pass that
// ran only in the skipped first frame still listed, fragments only where counted.
#include "pass_summary.hpp"

#include <gtest/gtest.h>

using namespace sw::vk;

TEST(PassSummary, MediansPerPassInTheOrderPassesFirstRan) {
    const std::vector<std::vector<PassTime>> frames = {
        {{"shadow", 9.0, 0}, {"lit", 30.0, 1000}},
        {{"lit", 10.0, 900}},
        {{"lit", 12.0, 800}, {"post", 1.0, 100}},
        {{"lit", 11.0, 700}, {"post", 3.0, 300}},
    };
    const FrameSummary summary = summarizeFrames(frames, 1);
    ASSERT_EQ(summary.passes.size(), 3u);
    EXPECT_EQ(summary.passes[0].name, "shadow");
    EXPECT_EQ(summary.passes[0].frames, 1u); // only in the first frame, which the total skips
    EXPECT_DOUBLE_EQ(summary.passes[1].milliseconds, 12.0); // of 30, 10, 12, 11
    EXPECT_EQ(summary.passes[1].fragments, 900);
    EXPECT_EQ(summary.passes[2].name, "post");
    EXPECT_EQ(summary.passes[2].fragments, 300); // the upper median of two
    EXPECT_DOUBLE_EQ(summary.milliseconds, 13.0); // totals 10, 13, 14 after the first
}

TEST(PassSummary, FragmentsStayUnknownWhereNotCountedAndFewFramesAreAllKept) {
    const std::vector<std::vector<PassTime>> frames = {{{"lit", 5.0, -1}}};
    const FrameSummary summary = summarizeFrames(frames, 1);
    ASSERT_EQ(summary.passes.size(), 1u);
    EXPECT_EQ(summary.passes[0].fragments, -1);
    EXPECT_DOUBLE_EQ(summary.milliseconds, 5.0);
    EXPECT_DOUBLE_EQ(summarizeFrames({}).milliseconds, 0.0);
}
