// Slot costs of individual constructs, against the D3D9 sequence fxc emits for them.
#include "glsl_fixture.hpp"
#include "sw/tiers/slot_costs.hpp"

#include <gtest/gtest.h>

#include <spirv/unified1/GLSL.std.450.h>
#include <spirv/unified1/spirv.hpp>

namespace sw::tiers::test {
namespace {

// A pixel shader returning `expression` of interpolants a, b, c, uniforms and sampler s.
std::string pixelShader(const std::string& expression, const std::string& body = {}) {
    return R"(#version 450
layout(location = 0) in vec4 a;
layout(location = 1) in vec4 b;
layout(location = 2) in vec4 c;
layout(location = 0) out vec4 colour;
layout(set = 0, binding = 0) uniform Params { mat4 m4; mat3 m3; vec4 k; float limit; };
layout(set = 0, binding = 1) uniform sampler2D s;
void main() {
)" + body + "    colour = " + expression + ";\n}\n";
}

SlotCounts slotsOf(const std::string& expression, Tier tier = Tier::PS20, const std::string& body = {}) {
    const Report report = analyzeGlsl(pixelShader(expression, body), Stage::Fragment, tier);
    return report.slots;
}

TEST(SlotCosts, MultiplyFeedingOnlyAnAddIsOneMad) {
    // spirv-opt already turns vec4 * vec4 + vec4 into Fma (1 slot); a vector times a
    // scalar stays OpVectorTimesScalar + OpFAdd, which the analyzer fuses.
    EXPECT_EQ(slotsOf("a * b + c").arithmetic, 1u);
    const Report report = analyzeGlsl(pixelShader("a * b.x + c"), Stage::Fragment, Tier::PS20);
    EXPECT_EQ(report.slots.arithmetic, 1u) << describe(report);
    EXPECT_EQ(report.fusedMultiplyAdds, 1u);
}

TEST(SlotCosts, MultiplyUsedTwiceIsNotFused) {
    // mul, add, add: the product is read twice, so it needs a register of its own.
    const Report report = analyzeGlsl(pixelShader("x + c + x", "    vec4 x = a * b.x;\n"), Stage::Fragment, Tier::PS20);
    EXPECT_EQ(report.slots.arithmetic, 3u) << describe(report);
    EXPECT_EQ(report.fusedMultiplyAdds, 0u);
}

TEST(SlotCosts, FreeModifiers) {
    EXPECT_EQ(slotsOf("-a.wzyx").arithmetic, 0u) << "negate and swizzle are source modifiers";
    EXPECT_EQ(slotsOf("clamp(a + b, 0.0, 1.0)").arithmetic, 1u) << "clamp to 0..1 is _sat";
    EXPECT_EQ(slotsOf("clamp(a + b, 0.25, 0.75)").arithmetic, 3u) << "add + max + min";
}

TEST(SlotCosts, StructCopyFromABlockIsFree) {
    // A block struct copied to a local one (dynamic index) stays an OpCopyLogical.
    const std::string source = R"(#version 450
layout(location = 0) out vec4 colour;
struct Light { vec4 position; vec4 colour; };
layout(set = 0, binding = 0) uniform Lights { Light lights[4]; int pick; };
void main() {
    Light light = lights[pick];
    colour = light.position + light.colour;
}
)";
    const std::vector<uint32_t> spirv = compileGlsl(source, Stage::Fragment);
    bool hasCopyLogical = false;
    for (size_t at = 5; at < spirv.size() && (spirv[at] >> 16) != 0; at += spirv[at] >> 16)
        hasCopyLogical = hasCopyLogical || (spirv[at] & 0xFFFF) == spv::OpCopyLogical;
    EXPECT_TRUE(hasCopyLogical) << "the case this test is for";
    const Report report = analyze(spirv, Stage::Fragment, Tier::PS20);
    EXPECT_EQ(report.verdict(), Verdict::Fits) << describe(report);
    EXPECT_EQ(report.slots.arithmetic, 1u);
    EXPECT_EQ(report.uniformVectors, 9u) << "8 for the light array, 1 for pick";
}

TEST(SlotCosts, LerpIsOneSlotInPs11AndTwoAfter) {
    EXPECT_EQ(slotsOf("mix(a, b, c)", Tier::PS11).arithmetic, 1u);
    EXPECT_EQ(slotsOf("mix(a, b, c)", Tier::PS20).arithmetic, 2u);
}

TEST(SlotCosts, MatrixTimesVector) {
    EXPECT_EQ(slotsOf("m4 * a").arithmetic, 4u) << "m4x4";
    EXPECT_EQ(slotsOf("vec4(m3 * a.xyz, 1.0)").arithmetic, 3u) << "m3x3";
}

TEST(SlotCosts, Functions) {
    EXPECT_EQ(slotsOf("vec4(dot(a, b))").arithmetic, 1u);
    EXPECT_EQ(slotsOf("min(a, b)").arithmetic, 1u);
    EXPECT_EQ(slotsOf("fract(a)").arithmetic, 1u);
    EXPECT_EQ(slotsOf("exp2(a)").arithmetic, 1u);
    EXPECT_EQ(slotsOf("step(a, b)").arithmetic, 1u);
    EXPECT_EQ(slotsOf("a / b").arithmetic, 2u) << "rcp + mul";
    EXPECT_EQ(slotsOf("sqrt(a)").arithmetic, 2u) << "rsq + rcp";
    EXPECT_EQ(slotsOf("vec4(cross(a.xyz, b.xyz), 1.0)").arithmetic, 2u) << "crs";
    EXPECT_EQ(slotsOf("vec4(normalize(a.xyz), 1.0)").arithmetic, 3u) << "nrm";
    EXPECT_EQ(slotsOf("pow(a, b)").arithmetic, 3u);
    EXPECT_EQ(slotsOf("vec4(length(a.xyz))").arithmetic, 3u);
    EXPECT_EQ(slotsOf("sin(a)").arithmetic, 8u) << "sincos";
}

TEST(SlotCosts, TextureSamplesByTier) {
    EXPECT_EQ(slotsOf("texture(s, a.xy)", Tier::PS20).texture, 1u);
    EXPECT_EQ(slotsOf("textureLod(s, a.xy, 0.0)", Tier::PS20).texture, 1u);
    EXPECT_EQ(slotsOf("texture(s, a.xy)", Tier::PS30).texture, 1u);
    EXPECT_EQ(slotsOf("textureLod(s, a.xy, 0.0)", Tier::PS30).texture, 2u) << "texldl";
    EXPECT_EQ(slotsOf("textureProj(s, a.xyz)", Tier::PS30).texture, 3u) << "texldp";
    EXPECT_EQ(slotsOf("textureGrad(s, a.xy, b.xy, c.xy)", Tier::PS30).texture, 3u) << "texldd";
}

TEST(SlotCosts, DiscardIfIsTexkillNotFlowControl) {
    const std::string body = "    if (a.x < 0.5) discard;\n";
    for (Tier tier : kAllTiers) {
        const Report report = analyzeGlsl(pixelShader("b", body), Stage::Fragment, tier);
        EXPECT_FALSE(report.flowControl) << describe(report);
        EXPECT_EQ(report.verdict(), Verdict::Fits) << describe(report);
        EXPECT_EQ(report.slots.texture, tier == Tier::PS30 ? 2u : 1u) << "texkill";
        EXPECT_EQ(report.slots.arithmetic, 1u) << "the comparison";
    }
}

TEST(SlotCosts, IfElseAtPs30) {
    // if (3) + else (1) + endif (1) around two texldl, on a uniform condition.
    const std::string body = "    vec4 r;\n"
                             "    if (limit > 0.5) r = textureLod(s, a.xy, 0.0); else r = textureLod(s, b.xy, 1.0);\n";
    const Report report = analyzeGlsl(pixelShader("r", body), Stage::Fragment, Tier::PS30);
    ASSERT_TRUE(report.flowControl) << describe(report);
    EXPECT_EQ(report.slots.flowControl, 5u) << describe(report);
    EXPECT_EQ(report.flowControlNesting, 1u);
}

TEST(SlotCostTable, EveryEntryIsConsistent) {
    for (uint32_t opcode = 0; opcode < 5000; ++opcode) {
        const SlotCost* cost = coreInstructionCost(opcode);
        if (!cost) continue;
        SCOPED_TRACE(cost->name);
        EXPECT_EQ(cost->instruction, opcode);
        const bool free = cost->kind == CostKind::Free || cost->kind == CostKind::FlowControl;
        EXPECT_EQ(cost->slots == 0, free);
        EXPECT_TRUE(!cost->loopCounter || cost->kind == CostKind::Integer);
    }
    for (uint32_t instruction = 0; instruction < GLSLstd450Count; ++instruction) {
        const SlotCost* cost = glslStd450Cost(instruction);
        if (!cost) continue;
        SCOPED_TRACE(cost->name);
        EXPECT_EQ(cost->instruction, instruction);
        EXPECT_GT(cost->slots, 0u);
    }
    // The costs the spec names.
    EXPECT_EQ(glslStd450Cost(GLSLstd450Normalize)->slots, 3u);
    EXPECT_EQ(glslStd450Cost(GLSLstd450Pow)->slots, 3u);
    EXPECT_EQ(glslStd450Cost(GLSLstd450Sin)->slots, 8u);
    EXPECT_EQ(coreInstructionCost(spv::OpDot)->slots, 1u);
    EXPECT_EQ(coreInstructionCost(spv::OpBitFieldInsert), nullptr) << "must stay without a cost";
    EXPECT_EQ(flowControlCosts().ifSlots, 3u);
    EXPECT_EQ(flowControlCosts().loopSlots + flowControlCosts().endloopSlots, 5u);
}

} // namespace
} // namespace sw::tiers::test
