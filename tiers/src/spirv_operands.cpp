#include "spirv_operands.hpp"

#include "spirv_grammar.hpp"
#include "spirv_names.hpp"

#include <spirv/unified1/spirv.hpp>

#include <string>

namespace sw::tiers {
namespace {

void addChecked(const SpirvModule& module, std::vector<uint32_t>& ids, uint32_t id) {
    module.require(id, "operand");
    ids.push_back(id);
}

// Operands the analyses read without checking again.
uint32_t minimumOperands(uint32_t opcode) {
    switch (opcode) {
    case spv::OpLoad: case spv::OpCompositeExtract: case spv::OpAccessChain: case spv::OpInBoundsAccessChain:
    case spv::OpCopyObject: case spv::OpSelectionMerge: case spv::OpVariable: return 1;
    case spv::OpStore: case spv::OpVectorShuffle: case spv::OpCompositeInsert: case spv::OpExtInst:
    case spv::OpLoopMerge: case spv::OpSwitch: case spv::OpCopyMemory: return 2;
    case spv::OpBranchConditional: return 3;
    default: return isImageSample(opcode) ? 2 : 0;
    }
}

// Index of the image-operands mask: after image and coordinate, and the depth reference.
uint32_t imageOperandsIndex(uint32_t opcode) { return isDrefSample(opcode) ? 3 : 2; }

} // namespace

std::vector<uint32_t> valueOperands(const SpirvModule& module, const Instruction& in) {
    std::vector<uint32_t> ids;
    const uint32_t count = module.operandCount(in);
    const uint32_t needed = minimumOperands(in.opcode);
    if (count < needed)
        throw InvalidSpirv(opcodeName(in.opcode) + " at word " + std::to_string(in.offset) + " has " +
                           std::to_string(count) + " operands, needs " + std::to_string(needed));
    auto range = [&](uint32_t begin, uint32_t end) {
        for (uint32_t i = begin; i < end && i < count; ++i) addChecked(module, ids, module.operand(in, i));
    };
    switch (in.opcode) {
    // Literals, labels or nothing that is a value.
    case spv::OpLine: case spv::OpNoLine: case spv::OpLabel: case spv::OpBranch: case spv::OpSelectionMerge:
    case spv::OpLoopMerge: case spv::OpReturn: case spv::OpKill: case spv::OpTerminateInvocation:
    case spv::OpUnreachable: case spv::OpFunctionEnd: case spv::OpNop: case spv::OpFunctionParameter:
    case spv::OpDemoteToHelperInvocation:
        break;
    case spv::OpFunction: break; // the function type is a type, not a value
    case spv::OpBranchConditional: case spv::OpSwitch: case spv::OpReturnValue: range(0, 1); break;
    case spv::OpLoad: range(0, 1); break; // then memory-access literals
    case spv::OpStore: case spv::OpCopyMemory: range(0, 2); break;
    case spv::OpVariable: range(1, 2); break; // storage class, then the optional initialiser
    case spv::OpVectorShuffle: range(0, 2); break; // then component literals
    case spv::OpCompositeExtract: range(0, 1); break;
    case spv::OpCompositeInsert: range(0, 2); break;
    case spv::OpExtInst: range(2, count); break; // set, instruction literal, then values
    case spv::OpFunctionCall: range(1, count); break;
    case spv::OpPhi:
        for (const PhiIncoming& incoming : phiIncoming(module, in)) ids.push_back(incoming.value);
        break;
    default:
        if (isImageSample(in.opcode)) {
            const uint32_t maskIndex = imageOperandsIndex(in.opcode);
            range(0, maskIndex);
            range(maskIndex + 1, count);
        } else if (const auto grammarIds = grammarIdOperands(module, in)) {
            for (const uint32_t id : *grammarIds) addChecked(module, ids, id);
        } else {
            range(0, count); // an opcode newer than the grammar: every operand taken for an id
        }
        break;
    }
    return ids;
}

std::vector<PhiIncoming> phiIncoming(const SpirvModule& module, const Instruction& phi) {
    std::vector<PhiIncoming> pairs;
    const uint32_t count = module.operandCount(phi);
    if (count % 2 != 0) throw InvalidSpirv("OpPhi %" + std::to_string(phi.resultId) + " has an odd operand count");
    for (uint32_t i = 0; i + 1 < count; i += 2) {
        const uint32_t value = module.operand(phi, i), parent = module.operand(phi, i + 1);
        module.require(value, "phi value");
        module.require(parent, "phi parent block");
        pairs.push_back({value, parent});
    }
    return pairs;
}

bool isImageSample(uint32_t opcode) {
    switch (opcode) {
    case spv::OpImageSampleImplicitLod: case spv::OpImageSampleExplicitLod:
    case spv::OpImageSampleDrefImplicitLod: case spv::OpImageSampleDrefExplicitLod:
    case spv::OpImageSampleProjImplicitLod: case spv::OpImageSampleProjExplicitLod:
    case spv::OpImageSampleProjDrefImplicitLod: case spv::OpImageSampleProjDrefExplicitLod:
    case spv::OpImageFetch:
        return true;
    default: return false;
    }
}

bool isImplicitLodSample(uint32_t opcode) {
    return opcode == spv::OpImageSampleImplicitLod || opcode == spv::OpImageSampleDrefImplicitLod ||
           opcode == spv::OpImageSampleProjImplicitLod || opcode == spv::OpImageSampleProjDrefImplicitLod;
}

bool isProjectiveSample(uint32_t opcode) {
    return opcode == spv::OpImageSampleProjImplicitLod || opcode == spv::OpImageSampleProjExplicitLod ||
           opcode == spv::OpImageSampleProjDrefImplicitLod || opcode == spv::OpImageSampleProjDrefExplicitLod;
}

bool isDrefSample(uint32_t opcode) {
    return opcode == spv::OpImageSampleDrefImplicitLod || opcode == spv::OpImageSampleDrefExplicitLod ||
           opcode == spv::OpImageSampleProjDrefImplicitLod || opcode == spv::OpImageSampleProjDrefExplicitLod;
}

bool isBlockTerminator(uint32_t opcode) {
    switch (opcode) {
    case spv::OpBranch: case spv::OpBranchConditional: case spv::OpSwitch: case spv::OpReturn:
    case spv::OpReturnValue: case spv::OpKill: case spv::OpUnreachable: case spv::OpTerminateInvocation:
        return true;
    default: return false;
    }
}

bool isDerivative(uint32_t opcode) {
    switch (opcode) {
    case spv::OpDPdx: case spv::OpDPdy: case spv::OpFwidth: case spv::OpDPdxFine: case spv::OpDPdyFine:
    case spv::OpFwidthFine: case spv::OpDPdxCoarse: case spv::OpDPdyCoarse: case spv::OpFwidthCoarse:
        return true;
    default: return false;
    }
}

uint32_t imageOperandsMask(const SpirvModule& module, const Instruction& sample) {
    const uint32_t index = imageOperandsIndex(sample.opcode);
    return module.operandCount(sample) > index ? module.operand(sample, index) : 0;
}

} // namespace sw::tiers
