#pragma once
// An estimate of the vec4 temporary registers (r#) a function needs: the most values
// live at once, in instruction order, over the values that occupy a register.
// It is an estimate: fxc's register allocator may do better or worse by one or two.
#include "control_flow.hpp"
#include "sw/tiers/spirv_module.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace sw::tiers {

enum class RegisterRole {
    None,     // no temporary: interface and constant registers, or no result
    Register, // the result takes a temporary (an instruction that costs slots, a phi, a local variable)
    Alias,    // a free rename of its operands (swizzle, negate, fused multiply): keeps them alive
};

struct TemporaryEstimate {
    uint32_t registers = 0;
    size_t at = 0; // body index where the most are live
};

// `operands` holds valueOperands() and `roles` the role of each body instruction.
TemporaryEstimate estimateTemporaries(const SpirvModule& module, std::span<const Instruction> body,
                             const std::vector<std::vector<uint32_t>>& operands,
                             const std::vector<RegisterRole>& roles, const ControlFlow& flow);

} // namespace sw::tiers
