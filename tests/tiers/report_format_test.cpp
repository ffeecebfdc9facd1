#include "glsl_fixture.hpp"
#include "json_report.hpp"
#include "sw/tiers/report_format.hpp"

#include <gtest/gtest.h>

namespace sw::tiers::test {
namespace {

TEST(ReportFormat, FxcStyleSummary) {
    const Report report = analyzeTestShader("falloff.frag", Tier::PS20);
    const std::string text = formatSummary(report, "falloff.frag");
    EXPECT_NE(text.find("falloff.frag [ps2.0]: approximately 9 instruction slots used (1 texture, 8 arithmetic)"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("verdict: fits"), std::string::npos) << text;
}

TEST(ReportFormat, ViolationLine) {
    Violation violation;
    violation.rule = "arithmetic slots";
    violation.message = "77 arithmetic slots, at most 64";
    violation.line = 42;
    violation.file = "shaders/lit.frag";
    EXPECT_EQ(formatViolation(violation, "ps2.0", "ignored.frag"), "shaders/lit.frag:42 [ps2.0] 77 arithmetic slots, at most 64");
    violation.line.reset();
    violation.file.clear();
    EXPECT_EQ(formatViolation(violation, "ps2.0", "x.frag"), "x.frag [ps2.0] 77 arithmetic slots, at most 64");
}

TEST(ReportFormat, JsonCarriesTheFigures) {
    const Report report = analyzeTestShader("falloff.frag", Tier::PS11);
    const std::string json = tierc::toJson(report);
    EXPECT_NE(json.find("\"tier\": \"ps1.1\""), std::string::npos) << json;
    EXPECT_NE(json.find("\"arithmetic_slots\": 8"), std::string::npos) << json;
    EXPECT_NE(json.find("\"verdict\": \"exceeds\""), std::string::npos) << json;
    EXPECT_NE(json.find("\"line\": 15"), std::string::npos) << json;
}

} // namespace
} // namespace sw::tiers::test
