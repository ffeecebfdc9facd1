#pragma once
// Names of SPIR-V opcodes and GLSL.std.450 instructions, for messages.
#include <cstdint>
#include <string>

namespace sw::tiers {

std::string opcodeName(uint32_t opcode);          // "OpBitFieldInsert", or "Op#1234" when unknown
std::string glslStd450Name(uint32_t instruction); // "Normalize", or "#99" when unknown

} // namespace sw::tiers
