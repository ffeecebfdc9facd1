#include "sw/tiers/slot_costs.hpp"

#include <spirv/unified1/GLSL.std.450.h>
#include <spirv/unified1/spirv.hpp>

#include <algorithm>
#include <iterator>

namespace sw::tiers {
namespace {

using K = CostKind;
using R = CostRule;

// Core SPIR-V instructions. Costs from the spec (docs/tiers.md) and Microsoft's D3D9
// asm reference: "free" are what D3D9 does with source/destination modifiers (negate,
// swizzle, write mask, _sat) or register naming (interface loads and stores, constants).
constexpr SlotCost kCoreCosts[] = {
    // Structure, debug info and register naming: no slots.
    {spv::OpNop, "nop", K::Free, R::Fixed, 0, 0, false, false, "none"},
    {spv::OpUndef, "undef", K::Free, R::Fixed, 0, 0, false, false, "none"},
    {spv::OpLine, "line info", K::Free, R::Fixed, 0, 0, false, false, "none"},
    {spv::OpNoLine, "line info", K::Free, R::Fixed, 0, 0, false, false, "none"},
    {spv::OpFunction, "function", K::Free, R::Fixed, 0, 0, false, false, "none"},
    {spv::OpFunctionEnd, "function end", K::Free, R::Fixed, 0, 0, false, false, "none"},
    {spv::OpLabel, "label", K::Free, R::Fixed, 0, 0, false, false, "none"},
    {spv::OpVariable, "local variable", K::Free, R::Fixed, 0, 0, false, false, "a temporary register"},
    {spv::OpLoad, "load", K::Free, R::Fixed, 0, 0, false, false, "register read"},
    {spv::OpStore, "store", K::Free, R::Fixed, 0, 0, false, false, "register write"},
    {spv::OpAccessChain, "access chain", K::Free, R::Fixed, 0, 0, false, false, "register naming"},
    {spv::OpInBoundsAccessChain, "access chain", K::Free, R::Fixed, 0, 0, false, false, "register naming"},
    {spv::OpCompositeConstruct, "vector construction", K::Free, R::Fixed, 0, 0, false, false, "write masks"},
    {spv::OpCompositeExtract, "component read", K::Free, R::Fixed, 0, 0, false, false, "swizzle"},
    {spv::OpCompositeInsert, "component write", K::Free, R::Fixed, 0, 0, false, false, "write mask"},
    {spv::OpVectorShuffle, "swizzle", K::Free, R::Fixed, 0, 0, false, false, "swizzle / write mask"},
    {spv::OpCopyObject, "copy", K::Free, R::Fixed, 0, 0, false, false, "register naming"},
    {spv::OpCopyLogical, "struct copy", K::Free, R::Fixed, 0, 0, false, false, "register naming (block to local layout)"},
    {spv::OpFNegate, "negation", K::Free, R::Fixed, 0, 0, false, false, "negate source modifier"},
    {spv::OpSampledImage, "sampler binding", K::Free, R::Fixed, 0, 0, false, false, "s# register"},
    {spv::OpImage, "sampler binding", K::Free, R::Fixed, 0, 0, false, false, "s# register"},
    {spv::OpTranspose, "transpose", K::Free, R::Fixed, 0, 0, false, false, "dp4 rows instead of mad columns"},
    {spv::OpPhi, "phi", K::Free, R::Fixed, 0, 0, false, false, "register allocation"},
    {spv::OpReturn, "return", K::Free, R::Fixed, 0, 0, false, false, "end of program"},
    {spv::OpUnreachable, "unreachable", K::Free, R::Fixed, 0, 0, false, false, "none"},
    // Branches and merges: the construct they form is costed with FlowControlCosts.
    {spv::OpBranch, "branch", K::FlowControl, R::Fixed, 0, 0, false, false, "see flow control"},
    {spv::OpBranchConditional, "branch", K::FlowControl, R::Fixed, 0, 0, false, false, "see flow control"},
    {spv::OpSwitch, "switch", K::FlowControl, R::Fixed, 0, 0, false, false, "see flow control"},
    {spv::OpSelectionMerge, "if", K::FlowControl, R::Fixed, 0, 0, false, false, "see flow control"},
    {spv::OpLoopMerge, "loop", K::FlowControl, R::Fixed, 0, 0, false, false, "see flow control"},

    // Arithmetic: one slot for 1 to 4 components (D3D9 registers are vec4).
    {spv::OpFAdd, "add", K::Arithmetic, R::Fixed, 1, 0, false, false, "add"},
    {spv::OpFSub, "subtraction", K::Arithmetic, R::Fixed, 1, 0, false, false, "add with negated source"},
    {spv::OpFMul, "multiplication", K::Arithmetic, R::Fixed, 1, 0, false, false, "mul (mad with an add)"},
    {spv::OpVectorTimesScalar, "multiplication", K::Arithmetic, R::Fixed, 1, 0, false, false, "mul"},
    {spv::OpDot, "dot", K::Arithmetic, R::Fixed, 1, 0, false, false, "dp3 / dp4"},
    {spv::OpFDiv, "division", K::Arithmetic, R::ConstantDivisor, 2, 1, true, false, "rcp + mul; mul by 1/c"},
    {spv::OpFMod, "mod", K::Arithmetic, R::Fixed, 4, 0, true, false, "rcp + mul + frc + mad"},
    {spv::OpFRem, "remainder", K::Arithmetic, R::Fixed, 4, 0, true, false, "rcp + mul + frc + mad"},
    {spv::OpMatrixTimesVector, "matrix x vector", K::Arithmetic, R::PerResultComponent, 1, 0, false, false,
     "m4x4 / m3x3 / m3x4 (one dp per result component)"},
    {spv::OpVectorTimesMatrix, "vector x matrix", K::Arithmetic, R::PerResultComponent, 1, 0, false, false,
     "one dp per result component"},
    {spv::OpMatrixTimesScalar, "matrix x scalar", K::Arithmetic, R::PerResultColumn, 1, 0, false, false,
     "mul per column"},
    {spv::OpMatrixTimesMatrix, "matrix x matrix", K::Arithmetic, R::PerResultElement, 1, 0, false, false,
     "an m4x4 per column"},
    {spv::OpOuterProduct, "outer product", K::Arithmetic, R::PerResultColumn, 1, 0, false, false, "mul per column"},
    // Comparisons and selection: cmp / slt / sge, one slot.
    {spv::OpFOrdEqual, "comparison", K::Arithmetic, R::Fixed, 1, 0, false, false, "cmp / slt / sge"},
    {spv::OpFUnordEqual, "comparison", K::Arithmetic, R::Fixed, 1, 0, false, false, "cmp / slt / sge"},
    {spv::OpFOrdNotEqual, "comparison", K::Arithmetic, R::Fixed, 1, 0, false, false, "cmp / slt / sge"},
    {spv::OpFUnordNotEqual, "comparison", K::Arithmetic, R::Fixed, 1, 0, false, false, "cmp / slt / sge"},
    {spv::OpFOrdLessThan, "comparison", K::Arithmetic, R::Fixed, 1, 0, false, false, "cmp / slt"},
    {spv::OpFUnordLessThan, "comparison", K::Arithmetic, R::Fixed, 1, 0, false, false, "cmp / slt"},
    {spv::OpFOrdGreaterThan, "comparison", K::Arithmetic, R::Fixed, 1, 0, false, false, "cmp / slt"},
    {spv::OpFUnordGreaterThan, "comparison", K::Arithmetic, R::Fixed, 1, 0, false, false, "cmp / slt"},
    {spv::OpFOrdLessThanEqual, "comparison", K::Arithmetic, R::Fixed, 1, 0, false, false, "cmp / sge"},
    {spv::OpFUnordLessThanEqual, "comparison", K::Arithmetic, R::Fixed, 1, 0, false, false, "cmp / sge"},
    {spv::OpFOrdGreaterThanEqual, "comparison", K::Arithmetic, R::Fixed, 1, 0, false, false, "cmp / sge"},
    {spv::OpFUnordGreaterThanEqual, "comparison", K::Arithmetic, R::Fixed, 1, 0, false, false, "cmp / sge"},
    {spv::OpSelect, "select", K::Arithmetic, R::Fixed, 1, 0, false, false, "cmp"},
    // Booleans live in float registers as 0/1: and = mul, or = max, not = 1 - x.
    {spv::OpLogicalAnd, "logical and", K::Arithmetic, R::Fixed, 1, 0, false, false, "mul"},
    {spv::OpLogicalOr, "logical or", K::Arithmetic, R::Fixed, 1, 0, false, false, "max"},
    {spv::OpLogicalNot, "logical not", K::Arithmetic, R::Fixed, 1, 0, false, false, "add 1 - x"},
    {spv::OpLogicalEqual, "logical equal", K::Arithmetic, R::Fixed, 1, 0, false, false, "cmp"},
    {spv::OpLogicalNotEqual, "logical not-equal", K::Arithmetic, R::Fixed, 1, 0, false, false, "cmp"},
    {spv::OpAny, "any", K::Arithmetic, R::Fixed, 2, 0, false, false, "dp4 + cmp"},
    {spv::OpAll, "all", K::Arithmetic, R::Fixed, 2, 0, false, false, "dp4 + cmp"},
    // Derivatives: dsx / dsy (ps_2_x/ps_3_0 only); fwidth = |dsx| + |dsy|.
    {spv::OpDPdx, "dFdx", K::Derivative, R::Fixed, 1, 0, false, false, "dsx"},
    {spv::OpDPdy, "dFdy", K::Derivative, R::Fixed, 1, 0, false, false, "dsy"},
    {spv::OpDPdxFine, "dFdxFine", K::Derivative, R::Fixed, 1, 0, false, false, "dsx"},
    {spv::OpDPdyFine, "dFdyFine", K::Derivative, R::Fixed, 1, 0, false, false, "dsy"},
    {spv::OpDPdxCoarse, "dFdxCoarse", K::Derivative, R::Fixed, 1, 0, false, false, "dsx"},
    {spv::OpDPdyCoarse, "dFdyCoarse", K::Derivative, R::Fixed, 1, 0, false, false, "dsy"},
    {spv::OpFwidth, "fwidth", K::Derivative, R::Fixed, 3, 0, false, false, "dsx + dsy + add |a|+|b|"},
    {spv::OpFwidthFine, "fwidthFine", K::Derivative, R::Fixed, 3, 0, false, false, "dsx + dsy + add"},
    {spv::OpFwidthCoarse, "fwidthCoarse", K::Derivative, R::Fixed, 3, 0, false, false, "dsx + dsy + add"},

    // Texture: 1 slot each in ps1.x/ps2.0 (counted against the texture budget); in
    // ps3.0/vs3.0 texldl is 2 slots, texldp 3 (texldd: FlowControlCosts).
    {spv::OpImageSampleImplicitLod, "texture", K::Texture, R::Sm3Slots, 1, 1, false, false, "texld / texldb"},
    {spv::OpImageSampleExplicitLod, "textureLod", K::Texture, R::Sm3Slots, 1, 2, false, false, "texldl"},
    {spv::OpImageSampleDrefImplicitLod, "shadow texture", K::Texture, R::Sm3Slots, 1, 1, false, false, "texld"},
    {spv::OpImageSampleDrefExplicitLod, "shadow textureLod", K::Texture, R::Sm3Slots, 1, 2, false, false, "texldl"},
    {spv::OpImageSampleProjImplicitLod, "textureProj", K::Texture, R::Sm3Slots, 1, 3, false, false, "texldp"},
    {spv::OpImageSampleProjExplicitLod, "textureProjLod", K::Texture, R::Sm3Slots, 1, 3, false, false, "texldp"},
    {spv::OpImageSampleProjDrefImplicitLod, "shadow textureProj", K::Texture, R::Sm3Slots, 1, 3, false, false,
     "texldp"},
    {spv::OpImageSampleProjDrefExplicitLod, "shadow textureProjLod", K::Texture, R::Sm3Slots, 1, 3, false, false,
     "texldp"},
    {spv::OpImageFetch, "texelFetch", K::Texture, R::Sm3Slots, 1, 2, false, false, "texldl at point sampling"},
    // discard: texkill, a texture instruction in ps1.x/ps2.0; 2 slots in ps3.0.
    {spv::OpKill, "discard", K::Texture, R::Sm3Slots, 1, 2, false, false, "texkill"},
    {spv::OpTerminateInvocation, "discard", K::Texture, R::Sm3Slots, 1, 2, false, false, "texkill"},
    {spv::OpDemoteToHelperInvocation, "discard", K::Texture, R::Sm3Slots, 1, 2, false, false, "texkill"},

    // Integer work: none below ps3.0, and in ps3.0 only the aL loop counter, which
    // loop/endloop step and compare for free.
    {spv::OpIAdd, "integer add", K::Integer, R::Fixed, 1, 0, false, true, "loop counter step"},
    {spv::OpISub, "integer subtraction", K::Integer, R::Fixed, 1, 0, false, true, "loop counter step"},
    {spv::OpIEqual, "integer comparison", K::Integer, R::Fixed, 1, 0, false, true, "loop counter test"},
    {spv::OpINotEqual, "integer comparison", K::Integer, R::Fixed, 1, 0, false, true, "loop counter test"},
    {spv::OpSLessThan, "integer comparison", K::Integer, R::Fixed, 1, 0, false, true, "loop counter test"},
    {spv::OpSLessThanEqual, "integer comparison", K::Integer, R::Fixed, 1, 0, false, true, "loop counter test"},
    {spv::OpSGreaterThan, "integer comparison", K::Integer, R::Fixed, 1, 0, false, true, "loop counter test"},
    {spv::OpSGreaterThanEqual, "integer comparison", K::Integer, R::Fixed, 1, 0, false, true, "loop counter test"},
    {spv::OpULessThan, "integer comparison", K::Integer, R::Fixed, 1, 0, false, true, "loop counter test"},
    {spv::OpULessThanEqual, "integer comparison", K::Integer, R::Fixed, 1, 0, false, true, "loop counter test"},
    {spv::OpUGreaterThan, "integer comparison", K::Integer, R::Fixed, 1, 0, false, true, "loop counter test"},
    {spv::OpUGreaterThanEqual, "integer comparison", K::Integer, R::Fixed, 1, 0, false, true, "loop counter test"},
    {spv::OpIMul, "integer multiplication", K::Integer, R::Fixed, 1, 0, false, false, "none"},
    {spv::OpSDiv, "integer division", K::Integer, R::Fixed, 1, 0, false, false, "none"},
    {spv::OpUDiv, "integer division", K::Integer, R::Fixed, 1, 0, false, false, "none"},
    {spv::OpSMod, "integer mod", K::Integer, R::Fixed, 1, 0, false, false, "none"},
    {spv::OpSRem, "integer remainder", K::Integer, R::Fixed, 1, 0, false, false, "none"},
    {spv::OpUMod, "integer mod", K::Integer, R::Fixed, 1, 0, false, false, "none"},
    {spv::OpSNegate, "integer negation", K::Integer, R::Fixed, 1, 0, false, false, "none"},
    {spv::OpShiftLeftLogical, "shift", K::Integer, R::Fixed, 1, 0, false, false, "none"},
    {spv::OpShiftRightLogical, "shift", K::Integer, R::Fixed, 1, 0, false, false, "none"},
    {spv::OpShiftRightArithmetic, "shift", K::Integer, R::Fixed, 1, 0, false, false, "none"},
    {spv::OpBitwiseAnd, "bitwise and", K::Integer, R::Fixed, 1, 0, false, false, "none"},
    {spv::OpBitwiseOr, "bitwise or", K::Integer, R::Fixed, 1, 0, false, false, "none"},
    {spv::OpBitwiseXor, "bitwise xor", K::Integer, R::Fixed, 1, 0, false, false, "none"},
    {spv::OpNot, "bitwise not", K::Integer, R::Fixed, 1, 0, false, false, "none"},
    {spv::OpConvertFToS, "float to int", K::Integer, R::Fixed, 1, 0, false, false, "none"},
    {spv::OpConvertFToU, "float to uint", K::Integer, R::Fixed, 1, 0, false, false, "none"},
    {spv::OpConvertSToF, "int to float", K::Integer, R::Fixed, 1, 0, false, false, "none"},
    {spv::OpConvertUToF, "uint to float", K::Integer, R::Fixed, 1, 0, false, false, "none"},
    {spv::OpBitcast, "bit cast", K::Integer, R::Fixed, 1, 0, false, false, "none"},
};

// GLSL.std.450 extended instructions.
constexpr SlotCost kGlslStd450Costs[] = {
    {GLSLstd450FAbs, "abs", K::Arithmetic, R::Fixed, 1, 0, false, false, "abs"},
    {GLSLstd450FSign, "sign", K::Arithmetic, R::Fixed, 2, 0, false, false, "cmp + cmp"},
    {GLSLstd450Fract, "fract", K::Arithmetic, R::Fixed, 1, 0, false, false, "frc"},
    {GLSLstd450Floor, "floor", K::Arithmetic, R::Fixed, 2, 0, false, false, "frc + add"},
    {GLSLstd450Ceil, "ceil", K::Arithmetic, R::Fixed, 2, 0, false, false, "frc of -x + add"},
    {GLSLstd450Trunc, "trunc", K::Arithmetic, R::Fixed, 4, 0, false, false, "frc + add + cmp + add"},
    {GLSLstd450Round, "round", K::Arithmetic, R::Fixed, 3, 0, false, false, "add 0.5 + frc + add"},
    {GLSLstd450RoundEven, "roundEven", K::Arithmetic, R::Fixed, 3, 0, false, false, "add 0.5 + frc + add"},
    {GLSLstd450Radians, "radians", K::Arithmetic, R::Fixed, 1, 0, false, false, "mul"},
    {GLSLstd450Degrees, "degrees", K::Arithmetic, R::Fixed, 1, 0, false, false, "mul"},
    {GLSLstd450FMin, "min", K::Arithmetic, R::Fixed, 1, 0, false, false, "min"},
    {GLSLstd450FMax, "max", K::Arithmetic, R::Fixed, 1, 0, false, false, "max"},
    {GLSLstd450NMin, "min", K::Arithmetic, R::Fixed, 1, 0, false, false, "min"},
    {GLSLstd450NMax, "max", K::Arithmetic, R::Fixed, 1, 0, false, false, "max"},
    {GLSLstd450FClamp, "clamp", K::Arithmetic, R::SaturateBounds, 2, 0, false, false, "max + min; _sat for 0..1"},
    {GLSLstd450NClamp, "clamp", K::Arithmetic, R::SaturateBounds, 2, 0, false, false, "max + min; _sat for 0..1"},
    {GLSLstd450FMix, "mix", K::Arithmetic, R::Ps1xSlots, 2, 1, false, false, "lrp (1 slot in ps1.x, 2 after)"},
    {GLSLstd450Step, "step", K::Arithmetic, R::Fixed, 1, 0, false, false, "sge"},
    {GLSLstd450SmoothStep, "smoothstep", K::Arithmetic, R::ConstantEdges, 7, 4, true, false,
     "add + add + rcp + mul_sat + mad + mul + mul; constant edges: mad_sat + mul + mad + mul"},
    {GLSLstd450Fma, "fma", K::Arithmetic, R::Fixed, 1, 0, false, false, "mad"},
    {GLSLstd450Exp2, "exp2", K::Arithmetic, R::Fixed, 1, 0, true, false, "exp"},
    {GLSLstd450Log2, "log2", K::Arithmetic, R::Fixed, 1, 0, true, false, "log"},
    {GLSLstd450Exp, "exp", K::Arithmetic, R::Fixed, 2, 0, true, false, "mul + exp"},
    {GLSLstd450Log, "log", K::Arithmetic, R::Fixed, 2, 0, true, false, "log + mul"},
    {GLSLstd450InverseSqrt, "inversesqrt", K::Arithmetic, R::Fixed, 1, 0, true, false, "rsq"},
    {GLSLstd450Sqrt, "sqrt", K::Arithmetic, R::Fixed, 2, 0, true, false, "rsq + rcp"},
    {GLSLstd450Pow, "pow", K::Arithmetic, R::Fixed, 3, 0, true, false, "pow (log + mul + exp)"},
    {GLSLstd450Normalize, "normalize", K::Arithmetic, R::Fixed, 3, 0, true, false, "nrm (dp3 + rsq + mul)"},
    {GLSLstd450Length, "length", K::Arithmetic, R::Fixed, 3, 0, true, false, "dp3 + rsq + rcp"},
    {GLSLstd450Distance, "distance", K::Arithmetic, R::Fixed, 4, 0, true, false, "add + dp3 + rsq + rcp"},
    {GLSLstd450Cross, "cross", K::Arithmetic, R::Fixed, 2, 0, false, false, "crs"},
    {GLSLstd450Reflect, "reflect", K::Arithmetic, R::Fixed, 3, 0, false, false, "dp3 + add + mad"},
    {GLSLstd450FaceForward, "faceforward", K::Arithmetic, R::Fixed, 2, 0, false, false, "dp3 + cmp"},
    {GLSLstd450Sin, "sin", K::Arithmetic, R::Fixed, 8, 0, true, false, "sincos"},
    {GLSLstd450Cos, "cos", K::Arithmetic, R::Fixed, 8, 0, true, false, "sincos"},
    {GLSLstd450Tan, "tan", K::Arithmetic, R::Fixed, 10, 0, true, false, "sincos + rcp + mul"},
    // Integer forms: no integer registers below ps3.0, and not loop-counter work in ps3.0.
    {GLSLstd450SAbs, "integer abs", K::Integer, R::Fixed, 1, 0, false, false, "none"},
    {GLSLstd450SSign, "integer sign", K::Integer, R::Fixed, 1, 0, false, false, "none"},
    {GLSLstd450SMin, "integer min", K::Integer, R::Fixed, 1, 0, false, false, "none"},
    {GLSLstd450SMax, "integer max", K::Integer, R::Fixed, 1, 0, false, false, "none"},
    {GLSLstd450UMin, "integer min", K::Integer, R::Fixed, 1, 0, false, false, "none"},
    {GLSLstd450UMax, "integer max", K::Integer, R::Fixed, 1, 0, false, false, "none"},
    {GLSLstd450SClamp, "integer clamp", K::Integer, R::Fixed, 1, 0, false, false, "none"},
    {GLSLstd450UClamp, "integer clamp", K::Integer, R::Fixed, 1, 0, false, false, "none"},
};

constexpr FlowControlCosts kFlowControlCosts{
    3, // if: D3D9 reference "if - ps", "if_comp - ps": 3 slots
    1, // else: 1 slot
    1, // endif: 1 slot
    3, // loop / rep: 3 slots
    2, // endloop / endrep: 2 slots
    3, // break_comp: 3 slots, like if_comp
    3, // texldd: 3 slots
};

template <size_t N>
const SlotCost* find(const SlotCost (&table)[N], uint32_t instruction) {
    const auto* found = std::find_if(std::begin(table), std::end(table),
                                     [instruction](const SlotCost& cost) { return cost.instruction == instruction; });
    return found == std::end(table) ? nullptr : found;
}

} // namespace

const SlotCost* coreInstructionCost(uint32_t opcode) { return find(kCoreCosts, opcode); }
const SlotCost* glslStd450Cost(uint32_t instruction) { return find(kGlslStd450Costs, instruction); }
const FlowControlCosts& flowControlCosts() { return kFlowControlCosts; }

} // namespace sw::tiers
