#pragma once
// The registers a function's interface takes, in Direct3D 9 terms: interpolated inputs
// (v#/t#) or vertex inputs, uniform vec4 constants (c#), samplers (s#), and any storage
// buffer (which Direct3D 9 lacks). Only variables the function uses count.
#include "sw/tiers/spirv_module.hpp"
#include "sw/tiers/tier.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace sw::tiers {

// Registers one use adds, and the body instruction that made it.
struct RegisterUse {
    uint32_t registers = 0;
    size_t at = 0;
};

struct ResourceUsage {
    std::vector<RegisterUse> inputs;
    std::vector<RegisterUse> uniformVectors;
    std::vector<RegisterUse> samplers;
    std::vector<RegisterUse> storageBuffers;
};

uint32_t totalRegisters(const std::vector<RegisterUse>& uses);

// vec4 registers a value of `typeId` takes: a scalar or vector 1, a matrix one per
// column (a mat4 is 4), arrays and structs the sum of their elements.
uint32_t registerCount(const SpirvModule& module, uint32_t typeId);

// `operands` holds valueOperands() of each body instruction.
ResourceUsage analyzeResourceUsage(const SpirvModule& module, std::span<const Instruction> body,
                                   const std::vector<std::vector<uint32_t>>& operands, Stage stage);

} // namespace sw::tiers
