#pragma once
// What each SPIR-V instruction costs in Direct3D 9 instruction slots: the sequence fxc
// would emit for it. The numbers live in one table, in slot_costs.cpp, each next to the
// D3D9 instruction it stands for. An instruction missing from the table has no cost and
// rejects the variant; it is never counted as 0.
#include <cstdint>

namespace sw::tiers {

enum class CostKind {
    Free,       // register moves, swizzles, modifiers, interface loads and stores
    Arithmetic, // ALU slots
    Texture,    // sample instructions and texkill (a texture instruction in ps1.x/ps2.0)
    Integer,    // integer ALU work: no integer registers below ps3.0
    Derivative, // dsx/dsy: an arithmetic slot, but only ps3.0 has them
    FlowControl,// branches and merges: costed per construct (FlowControlCosts)
};

// How the slot count of an entry depends on its operands or the tier.
enum class CostRule {
    Fixed,              // always `slots`
    ConstantDivisor,    // `slots`; `constantSlots` when operand 1 is a constant (mul by 1/c)
    ConstantEdges,      // `slots`; `constantSlots` when operands 0 and 1 are constants (smoothstep)
    SaturateBounds,     // `slots`; `constantSlots` (the _sat modifier) when the bounds are 0 and 1
    Ps1xSlots,          // `slots`; `constantSlots` in ps1.x (lrp is one slot there)
    Sm3Slots,           // `slots`; `constantSlots` in ps3.0/vs3.0 (texldl 2, texldp 3, texkill 2)
    PerResultComponent, // `slots` per component of the result (m4x4: 4 dp4)
    PerResultColumn,    // `slots` per column of the result matrix
    PerResultElement,   // `slots` per column times rows of the result (matrix x matrix)
};

struct SlotCost {
    uint32_t instruction; // SPIR-V opcode, or GLSL.std.450 instruction number
    const char* name;     // what the shader author wrote: "normalize", "division"
    CostKind kind;
    CostRule rule;
    uint32_t slots;
    uint32_t constantSlots; // the alternative count of `rule`
    // Needs rcp/rsq/exp/log/sincos, which ps1.x lacks. For ConstantDivisor/ConstantEdges
    // only the variable form (`slots`) needs them.
    bool needsSm2;
    bool loopCounter;     // integer op that a ps3.0 aL loop counter does for free
    const char* d3d;      // the D3D9 sequence, from Microsoft's D3D9 asm reference
};

const SlotCost* coreInstructionCost(uint32_t opcode);
const SlotCost* glslStd450Cost(uint32_t instruction);

// ps3.0/vs3.0 flow-control instructions (D3D9 reference, "Instruction slots" per page),
// and the extra slots of an explicit-gradient sample (texldd).
struct FlowControlCosts {
    uint32_t ifSlots;      // if / if_comp / if bool
    uint32_t elseSlots;
    uint32_t endifSlots;
    uint32_t loopSlots;    // loop / rep
    uint32_t endloopSlots; // endloop / endrep
    uint32_t breakSlots;   // break_comp, a conditional break out of a loop
    uint32_t gradientSampleSm3Slots; // texldd
};
const FlowControlCosts& flowControlCosts();

} // namespace sw::tiers
