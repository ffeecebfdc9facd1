#pragma once
// Data flow over the SSA graph of one function, through loads and stores of
// Function/Private variables: how many levels of texture indirection each value
// carries (for dependent reads), and whether it can differ between invocations
// (for derivatives inside non-uniform flow control).
#include "control_flow.hpp"
#include "sw/tiers/spirv_module.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace sw::tiers {

struct ValueFlow {
    // Per id: the highest indirection level of a sample the value depends on; for a
    // sample, its own level (1 + the level of its coordinate).
    std::vector<uint32_t> textureLevel;
    std::vector<bool> varying;
    uint32_t maxSampleLevel = 0;
    bool unbounded = false; // a sample feeds its own coordinate around a loop
};

// `operands` holds valueOperands() of each body instruction.
ValueFlow analyzeValueFlow(const SpirvModule& module, std::span<const Instruction> body,
                           const std::vector<std::vector<uint32_t>>& operands, const ControlFlow& flow);

// The variable behind a pointer (through access chains), 0 when there is none.
uint32_t rootVariable(const SpirvModule& module, uint32_t pointer);

// True when `value` is an interpolant as loaded, at most swizzled: what ps1.1 accepts
// as a texture coordinate.
bool isUnmodifiedInterpolant(const SpirvModule& module, uint32_t value);

} // namespace sw::tiers
