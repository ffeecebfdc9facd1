// The sanity cases of the tier model (/work/shared/spec/tiers.md, docs/tiers.md).
#include "glsl_fixture.hpp"

#include <gtest/gtest.h>

namespace sw::tiers::test {
namespace {

// --- The article's falloff + specular pixel shader ----------------------------------

TEST(FalloffShader, CountsOneTextureAndEightArithmeticSlots) {
    const Report report = analyzeTestShader("falloff.frag", Tier::PS20);
    EXPECT_EQ(report.slots.texture, 1u) << describe(report);
    EXPECT_EQ(report.slots.arithmetic, 8u) << describe(report);
    EXPECT_EQ(report.slots.total(), 9u);
    EXPECT_EQ(report.dependentDepth, 1u);
    EXPECT_EQ(report.samplers, 1u);
    EXPECT_EQ(report.interpolants, 3u);
    EXPECT_FALSE(report.flowControl);
}

TEST(FalloffShader, FitsPs20) {
    const Report report = analyzeTestShader("falloff.frag", Tier::PS20);
    EXPECT_EQ(report.verdict(), Verdict::Fits) << describe(report);
    EXPECT_EQ(report.model, "ps2.0");
}

TEST(FalloffShader, ExceedsPs11NamingNormalizeAndPow) {
    const Report report = analyzeTestShader("falloff.frag", Tier::PS11);
    EXPECT_EQ(report.verdict(), Verdict::Exceeds);
    const Violation* normalize = findViolation(report, "function normalize");
    const Violation* pow = findViolation(report, "function pow");
    ASSERT_NE(normalize, nullptr) << describe(report);
    ASSERT_NE(pow, nullptr) << describe(report);
    EXPECT_EQ(normalize->line, 15u) << "the line of normalize() in falloff.frag";
    EXPECT_EQ(pow->line, 17u) << "the line of pow() in falloff.frag";
    EXPECT_EQ(normalize->file, "falloff.frag");
    // Nothing else is wrong with it at ps1.1: 8 arithmetic slots is exactly the budget.
    EXPECT_EQ(report.violations.size(), 2u) << describe(report);
}

// --- 8 multiply-adds of interpolants fit ps1.1, 9 do not -----------------------------

TEST(MadChain, EightMadsFitPs11) {
    const Report report = analyzeTestShader("mad_chain.frag", Tier::PS11);
    EXPECT_EQ(report.slots.arithmetic, 8u) << describe(report);
    EXPECT_EQ(report.verdict(), Verdict::Fits) << describe(report);
}

TEST(MadChain, NineMadsExceedPs11) {
    const Report report = analyzeTestShader("mad_chain.frag", Tier::PS11, {{"EXTRA_MAD", ""}});
    EXPECT_EQ(report.slots.arithmetic, 9u) << describe(report);
    const Violation* arithmetic = findViolation(report, "arithmetic slots");
    ASSERT_NE(arithmetic, nullptr) << describe(report);
    EXPECT_EQ(arithmetic->used, 9u);
    EXPECT_EQ(arithmetic->allowed, 8u);
    EXPECT_EQ(arithmetic->line, 19u) << "the ninth mad";
    EXPECT_EQ(arithmetic->message, "9 arithmetic slots, at most 8");
}

// --- Dependent reads -------------------------------------------------------------------

// A chain of `levels` samples, each sampling at the previous result.
std::string dependentChain(int levels) {
    std::string source = R"(#version 450
layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 colour;
layout(set = 0, binding = 0) uniform sampler2D ramp;
void main() {
    vec4 t = texture(ramp, uv);
)";
    for (int i = 1; i < levels; ++i) source += "    t = texture(ramp, t.xy);\n";
    return source + "    colour = t;\n}\n";
}

TEST(DependentReads, RejectedAtPs11) {
    const Report report = analyzeGlsl(dependentChain(2), Stage::Fragment, Tier::PS11);
    EXPECT_EQ(report.dependentDepth, 2u);
    EXPECT_TRUE(hasViolation(report, "dependent read levels")) << describe(report);
}

TEST(DependentReads, Ps20AcceptsFourLevels) {
    const Report report = analyzeGlsl(dependentChain(4), Stage::Fragment, Tier::PS20);
    EXPECT_EQ(report.dependentDepth, 4u);
    EXPECT_EQ(report.verdict(), Verdict::Fits) << describe(report);
}

TEST(DependentReads, Ps20RejectsFiveLevels) {
    const Report report = analyzeGlsl(dependentChain(5), Stage::Fragment, Tier::PS20);
    EXPECT_EQ(report.dependentDepth, 5u);
    const Violation* depth = findViolation(report, "dependent read levels");
    ASSERT_NE(depth, nullptr) << describe(report);
    EXPECT_EQ(depth->used, 5u);
    EXPECT_EQ(depth->allowed, 4u);
}

TEST(DependentReads, Ps30HasNoLimit) {
    const Report report = analyzeGlsl(dependentChain(6), Stage::Fragment, Tier::PS30);
    EXPECT_EQ(report.dependentDepth, 6u);
    EXPECT_EQ(report.verdict(), Verdict::Fits) << describe(report);
}

TEST(DependentReads, TracedThroughLocalArrays) {
    // A dynamically indexed local array stays in memory after optimisation; the
    // dependency must be followed through its store and load.
    const std::string source = R"(#version 450
layout(location = 0) in vec2 uv;
layout(location = 1) flat in int pick;
layout(location = 0) out vec4 colour;
layout(set = 0, binding = 0) uniform sampler2D ramp;
void main() {
    vec2 coords[2];
    coords[0] = uv;
    coords[1] = texture(ramp, uv).xy;
    colour = texture(ramp, coords[pick & 1]);
}
)";
    const Report report = analyzeGlsl(source, Stage::Fragment, Tier::PS30);
    EXPECT_EQ(report.dependentDepth, 2u) << describe(report);
}

// --- Loops -------------------------------------------------------------------------------

const char* kUniformLoop = R"(#version 450
layout(location = 0) in vec4 a;
layout(location = 0) out vec4 colour;
layout(set = 0, binding = 0) uniform Params { int count; vec4 bias; };
void main() {
    vec4 sum = vec4(0.0);
    for (int i = 0; i < count; ++i) sum = sum * a + bias;
    colour = sum;
}
)";

TEST(Loops, UniformTripCountRejectedAtPs20) {
    const Report report = analyzeGlsl(kUniformLoop, Stage::Fragment, Tier::PS20);
    EXPECT_TRUE(report.flowControl);
    EXPECT_TRUE(hasViolation(report, "flow-control constructs")) << describe(report);
}

TEST(Loops, UniformTripCountAcceptedAtPs30) {
    const Report report = analyzeGlsl(kUniformLoop, Stage::Fragment, Tier::PS30);
    EXPECT_TRUE(report.flowControl);
    EXPECT_EQ(report.verdict(), Verdict::Fits) << describe(report);
    // loop (3) + endloop (2); the counter is aL, free.
    EXPECT_EQ(report.slots.flowControl, 5u) << describe(report);
}

TEST(Loops, ConstantTripCountUnrollsAndFitsPs20) {
    const std::string source = R"(#version 450
layout(location = 0) in vec4 a;
layout(location = 1) in vec4 b;
layout(location = 0) out vec4 colour;
void main() {
    vec4 sum = a;
    for (int i = 0; i < 4; ++i) sum = sum * a + b;
    colour = sum;
}
)";
    const Report report = analyzeGlsl(source, Stage::Fragment, Tier::PS20);
    EXPECT_FALSE(report.flowControl) << "the compiler must unroll a constant-trip loop\n" << describe(report);
    EXPECT_EQ(report.integerOps, 0u) << "an unrolled loop leaves no counter";
    EXPECT_EQ(report.slots.arithmetic, 4u) << describe(report);
    EXPECT_EQ(report.verdict(), Verdict::Fits) << describe(report);
}

// --- A vertex shader sampling a texture ------------------------------------------------

const char* kTexturedVertex = R"(#version 450
layout(location = 0) in vec4 position;
layout(set = 0, binding = 0) uniform sampler2D heightMap;
void main() {
    float height = textureLod(heightMap, position.xy, 0.0).r;
    gl_Position = position + vec4(0.0, height, 0.0, 0.0);
}
)";

TEST(VertexTexture, RejectedAtVs11AndVs20) {
    for (Tier tier : {Tier::PS11, Tier::PS20}) {
        const Report report = analyzeGlsl(kTexturedVertex, Stage::Vertex, tier);
        EXPECT_TRUE(hasViolation(report, "texture reads")) << describe(report);
        EXPECT_TRUE(hasViolation(report, "samplers")) << describe(report);
        EXPECT_EQ(report.verdict(), Verdict::Exceeds);
        EXPECT_EQ(report.model[0], 'v');
    }
}

TEST(VertexTexture, AcceptedAtVs30) {
    const Report report = analyzeGlsl(kTexturedVertex, Stage::Vertex, Tier::PS30);
    EXPECT_EQ(report.model, "vs3.0");
    EXPECT_EQ(report.verdict(), Verdict::Fits) << describe(report);
    EXPECT_EQ(report.slots.texture, 2u) << "texldl is 2 slots in vs3.0";
}

} // namespace
} // namespace sw::tiers::test

namespace sw::tiers::test {
namespace {

// Compute has no Direct3D 9 model: it is parsed and counted, never rejected for budget.
TEST(ComputeStage, CountedButNotHeldToAPixelBudget) {
    const std::string source = R"(#version 450
layout(local_size_x = 64) in;
layout(set = 0, binding = 0) buffer Data { vec4 values[]; };
shared vec4 cache[64];
void main() {
    uint i = gl_GlobalInvocationID.x;
    cache[gl_LocalInvocationIndex] = values[i] * 2.0;
    barrier();
    values[i] = cache[(gl_LocalInvocationIndex + 1u) % 64u];
}
)";
    for (Tier tier : kAllTiers) {
        const Report report = analyzeGlsl(source, Stage::Compute, tier);
        EXPECT_EQ(report.model, "cs");
        EXPECT_EQ(report.verdict(), Verdict::Fits) << describe(report);
        EXPECT_GT(report.integerOps, 0u);
        ASSERT_FALSE(report.notes.empty()) << "the barrier has no slot cost and must be noted";
        EXPECT_NE(report.notes.front().find("has no slot cost"), std::string::npos);
    }
}

} // namespace
} // namespace sw::tiers::test
