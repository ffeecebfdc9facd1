#pragma once
// The ids among a core instruction's operands, read with the SPIR-V grammar's layout of
// that instruction (generated from SPIRV-Headers' spirv.core.grammar.json at build time):
// literals, enums and their literal parameters are skipped, whatever the instruction.
#include "sw/tiers/spirv_module.hpp"

#include <cstdint>
#include <optional>
#include <vector>

namespace sw::tiers {

// std::nullopt for an opcode the grammar does not know. The ids are not checked here.
std::optional<std::vector<uint32_t>> grammarIdOperands(const SpirvModule& module, const Instruction& instruction);

} // namespace sw::tiers
