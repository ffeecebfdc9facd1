#include "value_flow.hpp"

#include "spirv_operands.hpp"

#include <spirv/unified1/spirv.hpp>

#include <algorithm>

namespace sw::tiers {
namespace {

// Fixpoint passes before giving up and calling the depth unbounded; real shaders settle
// in two or three (one more per loop-carried dependency).
constexpr int kMaxPasses = 64;
// Access chains and swizzles are followed at most this deep on malformed input.
constexpr int kMaxChainDepth = 64;

bool isAccessChain(uint32_t opcode) {
    return opcode == spv::OpAccessChain || opcode == spv::OpInBoundsAccessChain || opcode == spv::OpCopyObject;
}

bool varyingStorage(uint32_t storageClass) {
    return storageClass == spv::StorageClassInput || storageClass == spv::StorageClassWorkgroup;
}

// The interpolant variable a value is an unmodified (swizzled) load of, 0 when it is not.
uint32_t interpolantSource(const SpirvModule& module, uint32_t value, int depth) {
    const Instruction* def = module.definition(value);
    if (!def || depth > kMaxChainDepth) return 0;
    switch (def->opcode) {
    case spv::OpLoad: {
        const uint32_t pointer = module.operand(*def, 0);
        // Only constant indices: a computed index is a computed coordinate.
        for (const Instruction* p = module.definition(pointer); p && isAccessChain(p->opcode);
             p = module.definition(module.operand(*p, 0))) {
            for (uint32_t i = 1; i < module.operandCount(*p); ++i)
                if (!module.isConstant(module.operand(*p, i))) return 0;
        }
        const uint32_t variable = rootVariable(module, pointer);
        return module.storageClassOfVariable(variable) == spv::StorageClassInput ? variable : 0;
    }
    case spv::OpCompositeExtract:
    case spv::OpCopyObject:
    case spv::OpCopyLogical:
        return interpolantSource(module, module.operand(*def, 0), depth + 1);
    case spv::OpVectorShuffle: {
        const uint32_t first = interpolantSource(module, module.operand(*def, 0), depth + 1);
        const uint32_t second = interpolantSource(module, module.operand(*def, 1), depth + 1);
        return first != 0 && first == second ? first : 0;
    }
    case spv::OpCompositeConstruct: {
        uint32_t source = 0;
        for (uint32_t i = 0; i < module.operandCount(*def); ++i) {
            const uint32_t component = interpolantSource(module, module.operand(*def, i), depth + 1);
            if (component == 0 || (source != 0 && component != source)) return 0;
            source = component;
        }
        return source;
    }
    default: return 0;
    }
}

} // namespace

uint32_t rootVariable(const SpirvModule& module, uint32_t pointer) {
    for (int depth = 0; depth < kMaxChainDepth; ++depth) {
        const Instruction* def = module.definition(pointer);
        if (!def) return 0;
        if (def->opcode == spv::OpVariable) return pointer;
        if (!isAccessChain(def->opcode)) return 0;
        pointer = module.operand(*def, 0);
    }
    return 0;
}

bool isUnmodifiedInterpolant(const SpirvModule& module, uint32_t value) {
    return interpolantSource(module, value, 0) != 0;
}

ValueFlow analyzeValueFlow(const SpirvModule& module, std::span<const Instruction> body,
                           const std::vector<std::vector<uint32_t>>& operands, const ControlFlow& flow) {
    ValueFlow result;
    result.textureLevel.assign(module.bound(), 0);
    result.varying.assign(module.bound(), false);

    // Globals: inputs and workgroup memory differ between invocations.
    for (const Instruction& in : module.instructions())
        if (in.opcode == spv::OpVariable && varyingStorage(module.operand(in, 0))) result.varying[in.resultId] = true;

    uint32_t samples = 0;
    for (const Instruction& in : body) samples += isImageSample(in.opcode) ? 1 : 0;
    // Without a cycle no level exceeds the number of samples; reaching cap means one.
    const uint32_t cap = samples + 1;

    // Phis in the merge block of a construct decided by a varying value are varying.
    std::vector<uint32_t> blockOfInstruction(body.size(), 0);
    for (size_t i = 0, block = 0; i < body.size(); ++i) {
        if (body[i].opcode == spv::OpLabel) block = body[i].resultId;
        blockOfInstruction[i] = static_cast<uint32_t>(block);
    }
    auto mergesVaryingConstruct = [&](uint32_t block) {
        const auto found = flow.constructByMerge.find(block);
        if (found == flow.constructByMerge.end()) return false;
        const FlowConstruct& construct = flow.constructs[static_cast<size_t>(found->second)];
        return std::any_of(construct.conditions.begin(), construct.conditions.end(),
                           [&](uint32_t c) { return result.varying[c]; });
    };

    bool changed = true;
    for (int pass = 0; changed && pass < kMaxPasses; ++pass) {
        changed = false;
        auto raise = [&](uint32_t id, uint32_t level, bool varying) {
            level = std::min(level, cap);
            if (level > result.textureLevel[id]) {
                result.textureLevel[id] = level;
                changed = true;
            }
            if (varying && !result.varying[id]) {
                result.varying[id] = true;
                changed = true;
            }
        };
        for (size_t i = 0; i < body.size(); ++i) {
            const Instruction& in = body[i];
            const std::vector<uint32_t>& used = operands[i];
            if (in.opcode == spv::OpStore) {
                // Memory remembers what was stored into it, so later loads depend on it.
                const uint32_t variable = rootVariable(module, used.at(0));
                if (variable != 0) raise(variable, result.textureLevel[used.at(1)], result.varying[used.at(1)]);
                continue;
            }
            if (in.resultId == 0) continue;
            uint32_t level = 0;
            bool varying = false;
            const size_t first = isImageSample(in.opcode) ? 1 : 0; // the sampler is no coordinate
            for (size_t k = 0; k < used.size(); ++k) {
                varying = varying || result.varying[used[k]];
                if (k >= first) level = std::max(level, result.textureLevel[used[k]]);
            }
            if (isImageSample(in.opcode)) level += 1;
            if (isDerivative(in.opcode)) varying = true;
            if (in.opcode == spv::OpPhi && mergesVaryingConstruct(blockOfInstruction[i])) varying = true;
            if (in.opcode == spv::OpLoad) {
                const uint32_t variable = rootVariable(module, used.at(0));
                if (variable != 0) {
                    level = std::max(level, result.textureLevel[variable]);
                    varying = varying || result.varying[variable];
                }
            }
            raise(in.resultId, level, varying);
        }
        if (changed && pass + 1 == kMaxPasses) result.unbounded = true;
    }
    for (size_t i = 0; i < body.size(); ++i) {
        if (!isImageSample(body[i].opcode)) continue;
        const uint32_t level = result.textureLevel[body[i].resultId];
        if (level >= cap) result.unbounded = true;
        result.maxSampleLevel = std::max(result.maxSampleLevel, level);
    }
    return result;
}

} // namespace sw::tiers
