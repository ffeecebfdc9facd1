#pragma once
// Which operands of an instruction are values (ids of other results), as opposed to
// literals and block labels; and a few opcode families the analyses ask about.
#include "sw/tiers/spirv_module.hpp"

#include <cstdint>
#include <vector>

namespace sw::tiers {

// Value operands of `instruction`; every id is checked to be in bound and defined
// (InvalidSpirv otherwise). For OpPhi: only the values, not the parent blocks.
std::vector<uint32_t> valueOperands(const SpirvModule& module, const Instruction& instruction);

// OpPhi's (value, parent block) pairs.
struct PhiIncoming {
    uint32_t value;
    uint32_t parentBlock;
};
std::vector<PhiIncoming> phiIncoming(const SpirvModule& module, const Instruction& phi);

bool isImageSample(uint32_t opcode);       // sample, sample-compare, projective or fetch
bool isImplicitLodSample(uint32_t opcode); // needs derivatives of its coordinate
bool isProjectiveSample(uint32_t opcode);
bool isDrefSample(uint32_t opcode);
bool isBlockTerminator(uint32_t opcode);
bool isDerivative(uint32_t opcode);

// The image-operands mask of a sample instruction, 0 when it has none.
uint32_t imageOperandsMask(const SpirvModule& module, const Instruction& sample);

} // namespace sw::tiers
