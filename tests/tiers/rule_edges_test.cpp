// Every rule at its edge: a shader using exactly the limit fits, one more exceeds. The
// limits come from limitsFor(), so the tests follow the table rather than repeat it.
#include "glsl_fixture.hpp"
#include "sw/tiers/limits.hpp"

#include <gtest/gtest.h>

#include <string>

namespace sw::tiers::test {
namespace {

std::string header(Stage stage) {
    return stage == Stage::Vertex ? "#version 450\n" : "#version 450\nlayout(location = 0) out vec4 colour;\n";
}
std::string writeResult(Stage stage, const std::string& value) {
    return stage == Stage::Vertex ? "    gl_Position = " + value + ";\n" : "    colour = " + value + ";\n";
}

// `count` multiply-adds in a dependent chain: `count` arithmetic slots.
std::string madChain(Stage stage, uint32_t count) {
    std::string source = header(stage) +
                         "layout(location = 0) in vec4 a;\nlayout(location = 1) in vec4 b;\n"
                         "void main() {\n    vec4 r = a;\n";
    for (uint32_t i = 0; i < count; ++i) source += i % 2 ? "    r = r * a + b;\n" : "    r = r * b + a;\n";
    return source + writeResult(stage, "r") + "}\n";
}

// `count` vec4 inputs summed.
std::string inputs(Stage stage, uint32_t count) {
    std::string source = header(stage);
    for (uint32_t i = 0; i < count; ++i)
        source += "layout(location = " + std::to_string(i) + ") in vec4 in" + std::to_string(i) + ";\n";
    source += "void main() {\n    vec4 r = in0;\n";
    for (uint32_t i = 1; i < count; ++i) source += "    r += in" + std::to_string(i) + ";\n";
    return source + writeResult(stage, "r") + "}\n";
}

// A uniform block with an array of `count` vec4s, of which the first and last are read
// (a member counts whole, as fxc reserves an array's registers).
std::string uniformVectors(Stage stage, uint32_t count) {
    return header(stage) + "layout(location = 0) in vec4 a;\n" +
           "layout(set = 0, binding = 0) uniform Constants { vec4 c[" + std::to_string(count) + "]; };\n" +
           "void main() {\n" + writeResult(stage, "a * c[0] + c[" + std::to_string(count - 1) + "]") + "}\n";
}

// `count` samplers, each sampled once at its own swizzle of an interpolant.
std::string samplers(uint32_t count) {
    static const char* swizzles[] = {"xy", "zw", "yx", "wz", "xz", "zx", "yw", "wy", "xw", "wx", "yz", "zy"};
    std::string source = header(Stage::Fragment) +
                         "layout(location = 0) in vec4 uv0;\nlayout(location = 1) in vec4 uv1;\n";
    for (uint32_t i = 0; i < count; ++i)
        source += "layout(set = 0, binding = " + std::to_string(i) + ") uniform sampler2D s" + std::to_string(i) + ";\n";
    source += "void main() {\n    vec4 r = vec4(0.0);\n";
    for (uint32_t i = 0; i < count; ++i)
        source += "    r += texture(s" + std::to_string(i) + ", uv" + std::to_string(i / 12 % 2) + "." +
                  swizzles[i % 12] + ");\n";
    return source + writeResult(Stage::Fragment, "r") + "}\n";
}

// `count` samples of one sampler at distinct swizzles of interpolants.
std::string samples(uint32_t count) {
    static const char* swizzles[] = {"xy", "zw", "yx", "wz", "xz", "zx", "yw", "wy", "xw", "wx", "yz", "zy"};
    std::string source = header(Stage::Fragment) + "layout(set = 0, binding = 0) uniform sampler2D s;\n";
    const uint32_t interpolants = count / 12 + 1;
    for (uint32_t i = 0; i < interpolants; ++i)
        source += "layout(location = " + std::to_string(i) + ") in vec4 uv" + std::to_string(i) + ";\n";
    source += "void main() {\n    vec4 r = vec4(0.0);\n";
    for (uint32_t i = 0; i < count; ++i)
        source += "    r += texture(s, uv" + std::to_string(i / 12) + "." + swizzles[i % 12] + ");\n";
    return source + writeResult(Stage::Fragment, "r") + "}\n";
}

// `count` values live at once: all computed before any is consumed.
std::string liveValues(Stage stage, uint32_t count) {
    std::string source = header(stage) +
                         "layout(location = 0) in vec4 a;\nlayout(location = 1) in vec4 b;\nvoid main() {\n";
    for (uint32_t i = 0; i < count; ++i)
        source += "    vec4 t" + std::to_string(i) + " = a * " + std::to_string(i + 2) + ".0 + b;\n";
    source += "    vec4 r = t0;\n";
    for (uint32_t i = 1; i < count; ++i) source += "    r += t" + std::to_string(i) + ";\n";
    return source + writeResult(stage, "r") + "}\n";
}

// `depth` nested loops with uniform trip counts.
std::string nestedLoops(uint32_t depth) {
    std::string source = header(Stage::Fragment) +
                         "layout(location = 0) in vec4 a;\n"
                         "layout(set = 0, binding = 0) uniform Params { int count; };\n"
                         "void main() {\n    vec4 r = vec4(0.0);\n";
    for (uint32_t i = 0; i < depth; ++i) {
        const std::string counter = "i" + std::to_string(i);
        source += "    for (int " + counter + " = 0; " + counter + " < count; ++" + counter + ")\n";
    }
    return source + "        r += a;\n" + writeResult(Stage::Fragment, "r") + "}\n";
}

const StageLimits& pixel(Tier tier) { return limitsFor(tier, Stage::Fragment); }
const StageLimits& vertex(Tier tier) { return limitsFor(tier, Stage::Vertex); }

void expectEdge(const std::string& atLimit, const std::string& overLimit, Stage stage, Tier tier,
                const std::string& rule, uint32_t limit) {
    SCOPED_TRACE(std::string(modelName(tier, stage)) + " " + rule);
    const Report fits = analyzeGlsl(atLimit, stage, tier);
    EXPECT_FALSE(hasViolation(fits, rule)) << describe(fits);
    const Report exceeds = analyzeGlsl(overLimit, stage, tier);
    const Violation* violation = findViolation(exceeds, rule);
    ASSERT_NE(violation, nullptr) << describe(exceeds);
    EXPECT_EQ(violation->used, limit + 1);
    EXPECT_EQ(violation->allowed, limit);
    EXPECT_EQ(exceeds.verdict(), Verdict::Exceeds);
}

TEST(RuleEdges, ArithmeticSlots) {
    for (Tier tier : {Tier::PS11, Tier::PS20}) {
        const uint32_t limit = pixel(tier).arithmeticSlots;
        expectEdge(madChain(Stage::Fragment, limit), madChain(Stage::Fragment, limit + 1), Stage::Fragment, tier,
                   "arithmetic slots", limit);
    }
}

TEST(RuleEdges, TotalSlots) {
    const uint32_t ps30 = pixel(Tier::PS30).totalSlots;
    expectEdge(madChain(Stage::Fragment, ps30), madChain(Stage::Fragment, ps30 + 1), Stage::Fragment, Tier::PS30,
               "instruction slots", ps30);
    for (Tier tier : kAllTiers) {
        const uint32_t limit = vertex(tier).totalSlots;
        expectEdge(madChain(Stage::Vertex, limit), madChain(Stage::Vertex, limit + 1), Stage::Vertex, tier,
                   "instruction slots", limit);
    }
}

TEST(RuleEdges, TextureSlots) {
    for (Tier tier : {Tier::PS11, Tier::PS20}) {
        const uint32_t limit = pixel(tier).textureSlots;
        expectEdge(samples(limit), samples(limit + 1), Stage::Fragment, tier, "texture slots", limit);
    }
}

TEST(RuleEdges, Interpolants) {
    for (Tier tier : kAllTiers) {
        const uint32_t limit = pixel(tier).inputs;
        expectEdge(inputs(Stage::Fragment, limit), inputs(Stage::Fragment, limit + 1), Stage::Fragment, tier,
                   "interpolants", limit);
    }
}

TEST(RuleEdges, VertexInputs) {
    for (Tier tier : kAllTiers) {
        const uint32_t limit = vertex(tier).inputs;
        expectEdge(inputs(Stage::Vertex, limit), inputs(Stage::Vertex, limit + 1), Stage::Vertex, tier,
                   "vertex inputs", limit);
    }
}

TEST(RuleEdges, UniformVectors) {
    for (Stage stage : {Stage::Fragment, Stage::Vertex}) {
        for (Tier tier : kAllTiers) {
            const uint32_t limit = limitsFor(tier, stage).uniformVectors;
            expectEdge(uniformVectors(stage, limit), uniformVectors(stage, limit + 1), stage, tier,
                       "uniform vec4 constants", limit);
        }
    }
}

// fxc allocated only the constants a shader reads: two vec4 members of a struct in a
// block are two registers, not the whole struct; an array counts as one whole range.
TEST(RuleEdges, UniformVectorsCountTheStructMembersRead) {
    const std::string source = header(Stage::Fragment) +
        "layout(location = 0) in vec4 a;\n"
        "struct Big { mat4 unusedMatrix; vec4 first; vec4 unused[20]; vec4 second; };\n"
        "layout(set = 0, binding = 0) uniform Block { Big big; };\n"
        "void main() {\n" + writeResult(Stage::Fragment, "a * big.first + big.second") + "}\n";
    const Report report = analyzeGlsl(source, Stage::Fragment, Tier::PS11);
    EXPECT_EQ(report.uniformVectors, 2u) << describe(report);
    EXPECT_FALSE(hasViolation(report, "uniform vec4 constants")) << describe(report);
    const std::string arrayElement = header(Stage::Fragment) +
        "layout(location = 0) in vec4 a;\n"
        "struct Big { vec4 first; vec4 items[20]; };\n"
        "layout(set = 0, binding = 0) uniform Block { Big big; };\n"
        "void main() {\n" + writeResult(Stage::Fragment, "a * big.items[3]") + "}\n";
    EXPECT_EQ(analyzeGlsl(arrayElement, Stage::Fragment, Tier::PS30).uniformVectors, 20u);
}

TEST(RuleEdges, Samplers) {
    for (Tier tier : kAllTiers) {
        const uint32_t limit = pixel(tier).samplers;
        expectEdge(samplers(limit), samplers(limit + 1), Stage::Fragment, tier, "samplers", limit);
    }
}

TEST(RuleEdges, Temporaries) {
    for (Stage stage : {Stage::Fragment, Stage::Vertex}) {
        for (Tier tier : kAllTiers) {
            const uint32_t limit = limitsFor(tier, stage).temporaries;
            expectEdge(liveValues(stage, limit), liveValues(stage, limit + 1), stage, tier, "temporaries", limit);
        }
    }
}

// ps1.1 texture reads land in t# registers: four samples combined with two temporaries fit,
// while the same four values computed in arithmetic need more temporaries than ps1.1 has.
TEST(RuleEdges, Ps11TextureReadsUseTextureRegisters) {
    const std::string samples = header(Stage::Fragment) +
        "layout(location = 0) in vec2 uv0;\nlayout(location = 1) in vec2 uv1;\n"
        "layout(location = 2) in vec2 uv2;\nlayout(location = 3) in vec2 uv3;\n"
        "layout(set = 0, binding = 0) uniform sampler2D s0;\nlayout(set = 0, binding = 1) uniform sampler2D s1;\n"
        "layout(set = 0, binding = 2) uniform sampler2D s2;\nlayout(set = 0, binding = 3) uniform sampler2D s3;\n"
        "void main() {\n    vec4 a = texture(s0, uv0); vec4 b = texture(s1, uv1);\n"
        "    vec4 c = texture(s2, uv2); vec4 d = texture(s3, uv3);\n"
        "    vec4 r = a * b + c * d;\n" + writeResult(Stage::Fragment, "r") + "}\n";
    const Report withSamples = analyzeGlsl(samples, Stage::Fragment, Tier::PS11);
    EXPECT_FALSE(hasViolation(withSamples, "temporaries")) << describe(withSamples);
    EXPECT_LE(withSamples.temporaries, 2u) << describe(withSamples);
    // The same shape from arithmetic: those values do take temporaries.
    const Report arithmetic = analyzeGlsl(liveValues(Stage::Fragment, 4), Stage::Fragment, Tier::PS11);
    EXPECT_TRUE(hasViolation(arithmetic, "temporaries")) << describe(arithmetic);
}

// vs1.1 indexes constants through a0 (mova): a float-to-int conversion used only as a
// uniform array index is allowed; the same conversion used as a number is an integer op.
TEST(RuleEdges, VertexAddressRegisterIndexing) {
    const std::string prefix = header(Stage::Vertex) +
        "layout(location = 0) in vec4 a;\n"
        "layout(set = 0, binding = 0) uniform Block { vec4 which; vec4 table[8]; };\n";
    const std::string indexed = prefix + "void main() {\n" +
        writeResult(Stage::Vertex, "a * table[int(which.x)]") + "}\n";
    const Report fits = analyzeGlsl(indexed, Stage::Vertex, Tier::PS11);
    EXPECT_FALSE(hasViolation(fits, "integer instructions")) << describe(fits);
    const std::string asNumber = prefix + "void main() {\n" +
        writeResult(Stage::Vertex, "a * float(int(which.x) * 3)") + "}\n";
    const Report exceeds = analyzeGlsl(asNumber, Stage::Vertex, Tier::PS11);
    EXPECT_TRUE(hasViolation(exceeds, "integer instructions")) << describe(exceeds);
}

TEST(RuleEdges, FlowControlNesting) {
    const uint32_t limit = pixel(Tier::PS30).flowControlNesting;
    expectEdge(nestedLoops(limit), nestedLoops(limit + 1), Stage::Fragment, Tier::PS30,
               "levels of flow-control nesting", limit);
}

TEST(RuleEdges, FlowControlBelowPs30) {
    for (Tier tier : {Tier::PS11, Tier::PS20}) {
        expectEdge(nestedLoops(0), nestedLoops(1), Stage::Fragment, tier, "flow-control constructs",
                   pixel(tier).flowControlConstructs);
    }
}

TEST(RuleEdges, DependentReadLevels) {
    // ps1.1: plain reads only (level 1); ps2.0: 4 levels.
    auto chain = [](uint32_t levels) {
        std::string source = header(Stage::Fragment) +
                             "layout(location = 0) in vec2 uv;\n"
                             "layout(set = 0, binding = 0) uniform sampler2D s;\n"
                             "void main() {\n    vec4 t = texture(s, uv);\n";
        for (uint32_t i = 1; i < levels; ++i) source += "    t = texture(s, t.xy);\n";
        return source + writeResult(Stage::Fragment, "t") + "}\n";
    };
    for (Tier tier : {Tier::PS11, Tier::PS20}) {
        const uint32_t limit = pixel(tier).dependentReadLevels;
        expectEdge(chain(limit), chain(limit + 1), Stage::Fragment, tier, "dependent read levels", limit);
    }
}

TEST(RuleEdges, ComputedTextureCoordinatesAtPs11) {
    const std::string swizzled = header(Stage::Fragment) +
                                 "layout(location = 0) in vec4 uv;\n"
                                 "layout(set = 0, binding = 0) uniform sampler2D s;\n"
                                 "void main() {\n" + writeResult(Stage::Fragment, "texture(s, uv.wz)") + "}\n";
    const std::string computed = header(Stage::Fragment) +
                                 "layout(location = 0) in vec4 uv;\n"
                                 "layout(set = 0, binding = 0) uniform sampler2D s;\n"
                                 "void main() {\n" + writeResult(Stage::Fragment, "texture(s, uv.xy * uv.zw)") + "}\n";
    expectEdge(swizzled, computed, Stage::Fragment, Tier::PS11, "computed texture coordinates", 0);
    EXPECT_EQ(analyzeGlsl(computed, Stage::Fragment, Tier::PS20).verdict(), Verdict::Fits);
}

TEST(RuleEdges, Derivatives) {
    const std::string none = header(Stage::Fragment) + "layout(location = 0) in vec4 a;\nvoid main() {\n" +
                             writeResult(Stage::Fragment, "a") + "}\n";
    const std::string one = header(Stage::Fragment) + "layout(location = 0) in vec4 a;\nvoid main() {\n" +
                            writeResult(Stage::Fragment, "dFdx(a)") + "}\n";
    for (Tier tier : {Tier::PS11, Tier::PS20}) expectEdge(none, one, Stage::Fragment, tier, "derivatives", 0);
    const Report ps30 = analyzeGlsl(one, Stage::Fragment, Tier::PS30);
    EXPECT_EQ(ps30.verdict(), Verdict::Fits) << describe(ps30);
    EXPECT_EQ(ps30.derivatives, 1u);
}

TEST(RuleEdges, Sm2FunctionsAtPs11) {
    const char* functions[][2] = {{"normalize(a.xyz).xyzz", "normalize"}, {"vec4(length(a))", "length"},
                                  {"sqrt(a)", "sqrt"},   {"inversesqrt(a)", "inversesqrt"},
                                  {"pow(a, b)", "pow"},  {"exp(a)", "exp"},
                                  {"log(a)", "log"},     {"sin(a)", "sin"},
                                  {"cos(a)", "cos"},     {"a / b", "division"}};
    const std::string none = header(Stage::Fragment) +
                             "layout(location = 0) in vec4 a;\nlayout(location = 1) in vec4 b;\nvoid main() {\n" +
                             writeResult(Stage::Fragment, "a * b") + "}\n";
    for (const auto& [call, name] : functions) {
        const std::string one = header(Stage::Fragment) +
                                "layout(location = 0) in vec4 a;\nlayout(location = 1) in vec4 b;\nvoid main() {\n" +
                                writeResult(Stage::Fragment, call) + "}\n";
        expectEdge(none, one, Stage::Fragment, Tier::PS11, std::string("function ") + name, 0);
        const Report ps20 = analyzeGlsl(one, Stage::Fragment, Tier::PS20);
        EXPECT_FALSE(hasViolation(ps20, std::string("function ") + name)) << describe(ps20);
    }
}

TEST(RuleEdges, DivisionByAConstantIsAMultiply) {
    const std::string source = header(Stage::Fragment) + "layout(location = 0) in vec4 a;\nvoid main() {\n" +
                               writeResult(Stage::Fragment, "a / 3.0") + "}\n";
    const Report report = analyzeGlsl(source, Stage::Fragment, Tier::PS11);
    EXPECT_EQ(report.verdict(), Verdict::Fits) << describe(report);
    EXPECT_EQ(report.slots.arithmetic, 1u);
}

TEST(RuleEdges, IntegersBelowPs30) {
    const std::string none = header(Stage::Fragment) +
                             "layout(set = 0, binding = 0) uniform Params { int count; float scale; };\n"
                             "void main() {\n" + writeResult(Stage::Fragment, "vec4(scale)") + "}\n";
    const std::string one = header(Stage::Fragment) +
                            "layout(set = 0, binding = 0) uniform Params { int count; float scale; };\n"
                            "void main() {\n" + writeResult(Stage::Fragment, "vec4(float(count))") + "}\n";
    for (Tier tier : {Tier::PS11, Tier::PS20}) expectEdge(none, one, Stage::Fragment, tier, "integer instructions", 0);
}

TEST(RuleEdges, IntegersAreLoopCountersOnlyAtPs30) {
    // The loop counter of a uniform loop is aL: fine. Integer arithmetic besides it is not.
    const std::string counterOnly = nestedLoops(1);
    const std::string arithmetic = header(Stage::Fragment) +
                                   "layout(set = 0, binding = 0) uniform Params { int count; };\n"
                                   "void main() {\n" + writeResult(Stage::Fragment, "vec4(float(count * 3))") + "}\n";
    const Report loop = analyzeGlsl(counterOnly, Stage::Fragment, Tier::PS30);
    EXPECT_FALSE(hasViolation(loop, "integer instructions")) << describe(loop);
    EXPECT_GT(loop.integerOps, 0u);
    const Report report = analyzeGlsl(arithmetic, Stage::Fragment, Tier::PS30);
    const Violation* integers = findViolation(report, "integer instructions");
    ASSERT_NE(integers, nullptr) << describe(report);
    EXPECT_EQ(integers->used, 2u) << "the multiply and the conversion";
}

TEST(RuleEdges, ImplicitLodInNonUniformFlowAtPs30) {
    auto loop = [](const std::string& bound, const std::string& sample) {
        return header(Stage::Fragment) +
               "layout(location = 0) in vec4 a;\n"
               "layout(set = 0, binding = 0) uniform sampler2D s;\n"
               "layout(set = 0, binding = 1) uniform Params { float limit; };\n"
               "void main() {\n    vec4 r = vec4(0.0);\n"
               "    for (float f = 0.0; f < " + bound + "; f += 1.0) r += " + sample + ";\n" +
               writeResult(Stage::Fragment, "r") + "}\n";
    };
    const std::string rule = "implicit-LOD samples or derivatives inside non-uniform flow control";
    // A uniform bound keeps all pixels of a quad together; a varying one does not.
    expectEdge(loop("limit", "texture(s, a.xy + r.xy)"), loop("a.z", "texture(s, a.xy + r.xy)"), Stage::Fragment,
               Tier::PS30, rule, 0);
    const Report explicitLod = analyzeGlsl(loop("a.z", "textureLod(s, a.xy + r.xy, 0.0)"), Stage::Fragment, Tier::PS30);
    EXPECT_EQ(explicitLod.verdict(), Verdict::Fits) << describe(explicitLod);
}

TEST(RuleEdges, VertexFlowControl) {
    const std::string loop = std::string("#version 450\nlayout(location = 0) in vec4 a;\n") +
                             "layout(set = 0, binding = 0) uniform Params { int count; };\n"
                             "void main() {\n    vec4 r = vec4(0.0);\n"
                             "    for (int i = 0; i < count; ++i) r += a;\n    gl_Position = r;\n}\n";
    const std::string straight = std::string("#version 450\nlayout(location = 0) in vec4 a;\n") +
                                 "void main() {\n    gl_Position = a;\n}\n";
    for (Tier tier : {Tier::PS11, Tier::PS20})
        expectEdge(straight, loop, Stage::Vertex, tier, "flow-control constructs", 0);
    EXPECT_EQ(analyzeGlsl(loop, Stage::Vertex, Tier::PS30).verdict(), Verdict::Fits);
}

// `count` samplers read by a vertex shader with explicit LOD.
std::string vertexSamplers(uint32_t count) {
    std::string source = "#version 450\nlayout(location = 0) in vec4 position;\n";
    for (uint32_t i = 0; i < count; ++i)
        source += "layout(set = 0, binding = " + std::to_string(i) + ") uniform sampler2D s" + std::to_string(i) + ";\n";
    source += "void main() {\n    vec4 r = position;\n";
    for (uint32_t i = 0; i < count; ++i) source += "    r += textureLod(s" + std::to_string(i) + ", position.xy, 0.0);\n";
    return source + "    gl_Position = r;\n}\n";
}

TEST(RuleEdges, VertexTextureReads) {
    for (Tier tier : {Tier::PS11, Tier::PS20})
        expectEdge(vertexSamplers(0), vertexSamplers(1), Stage::Vertex, tier, "texture reads", 0);
    const uint32_t limit = vertex(Tier::PS30).samplers;
    expectEdge(vertexSamplers(limit), vertexSamplers(limit + 1), Stage::Vertex, Tier::PS30, "samplers", limit);
}

TEST(RuleEdges, StorageBuffers) {
    const std::string none = header(Stage::Fragment) + "layout(location = 0) in vec4 a;\nvoid main() {\n" +
                             writeResult(Stage::Fragment, "a") + "}\n";
    const std::string one = header(Stage::Fragment) +
                            "layout(set = 0, binding = 0) readonly buffer Data { vec4 values[]; };\n"
                            "void main() {\n" + writeResult(Stage::Fragment, "values[0]") + "}\n";
    for (Tier tier : kAllTiers) expectEdge(none, one, Stage::Fragment, tier, "storage buffers", 0);
}

TEST(RuleEdges, InstructionWithoutACostRejectsTheVariant) {
    const std::string source = header(Stage::Fragment) +
                               "layout(set = 0, binding = 0) uniform Params { int a; int b; };\n"
                               "void main() {\n" +
                               writeResult(Stage::Fragment, "vec4(float(bitfieldInsert(a, b, 0, 4)))") + "}\n";
    for (Tier tier : kAllTiers) {
        const Report report = analyzeGlsl(source, Stage::Fragment, tier);
        const Violation* violation = findViolation(report, "OpBitFieldInsert has no slot cost");
        ASSERT_NE(violation, nullptr) << describe(report);
        EXPECT_EQ(violation->message, "OpBitFieldInsert has no slot cost");
        EXPECT_EQ(report.verdict(), Verdict::Exceeds);
    }
}

} // namespace
} // namespace sw::tiers::test
