#include "resource_usage.hpp"

#include <spirv/unified1/spirv.hpp>

#include <algorithm>
#include <set>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace sw::tiers {
namespace {

constexpr int kMaxTypeDepth = 32;                   // deeper nesting is malformed input
constexpr uint32_t kRegisterCountCeiling = 1u << 24; // counts saturate here, far above any limit

uint32_t saturatingAdd(uint32_t a, uint32_t b) { return std::min(kRegisterCountCeiling, a + std::min(b, kRegisterCountCeiling)); }
uint32_t saturatingMul(uint32_t a, uint32_t b) {
    const uint64_t product = static_cast<uint64_t>(a) * b;
    return static_cast<uint32_t>(std::min<uint64_t>(product, kRegisterCountCeiling));
}

uint32_t registers(const SpirvModule& module, uint32_t typeId, int depth) {
    if (depth > kMaxTypeDepth) throw InvalidSpirv("type %" + std::to_string(typeId) + " nests too deeply");
    const Instruction& type = module.require(typeId, "type");
    switch (type.opcode) {
    case spv::OpTypeBool: case spv::OpTypeInt: case spv::OpTypeFloat: case spv::OpTypeVector: return 1;
    case spv::OpTypeMatrix: return module.operand(type, 1);
    case spv::OpTypeArray: {
        const std::optional<uint32_t> length = module.constantInteger(module.operand(type, 1));
        if (!length) throw InvalidSpirv("array type %" + std::to_string(typeId) + " has no constant length");
        return saturatingMul(*length, registers(module, module.operand(type, 0), depth + 1));
    }
    case spv::OpTypeRuntimeArray: return registers(module, module.operand(type, 0), depth + 1);
    case spv::OpTypeStruct: {
        uint32_t sum = 0;
        for (uint32_t i = 0; i < module.operandCount(type); ++i)
            sum = saturatingAdd(sum, registers(module, module.operand(type, i), depth + 1));
        return sum;
    }
    default: return 0; // pointers, images, samplers: no value registers
    }
}

// Samplers a UniformConstant variable binds: sampled images and sampled textures, per
// array element. A separate `sampler` object is counted through the texture it samples.
uint32_t samplerCount(const SpirvModule& module, uint32_t typeId, int depth) {
    if (depth > kMaxTypeDepth) throw InvalidSpirv("type %" + std::to_string(typeId) + " nests too deeply");
    const Instruction& type = module.require(typeId, "type");
    switch (type.opcode) {
    case spv::OpTypeSampledImage: return 1;
    case spv::OpTypeImage: return module.operand(type, 5) == 2 ? 0 : 1; // Sampled = 2: a storage image
    case spv::OpTypeArray: {
        const std::optional<uint32_t> length = module.constantInteger(module.operand(type, 1));
        if (!length) throw InvalidSpirv("array type %" + std::to_string(typeId) + " has no constant length");
        return saturatingMul(*length, samplerCount(module, module.operand(type, 0), depth + 1));
    }
    case spv::OpTypeRuntimeArray: return samplerCount(module, module.operand(type, 0), depth + 1);
    default: return 0;
    }
}

// The struct a block variable holds (through arrays of blocks), or 0.
uint32_t blockStruct(const SpirvModule& module, uint32_t typeId) {
    for (int depth = 0; depth < kMaxTypeDepth; ++depth) {
        const Instruction& type = module.require(typeId, "type");
        if (type.opcode == spv::OpTypeStruct) return typeId;
        if (type.opcode != spv::OpTypeArray && type.opcode != spv::OpTypeRuntimeArray) return 0;
        typeId = module.operand(type, 0);
    }
    return 0;
}

} // namespace

uint32_t totalRegisters(const std::vector<RegisterUse>& uses) {
    uint32_t sum = 0;
    for (const RegisterUse& use : uses) sum = saturatingAdd(sum, use.registers);
    return sum;
}

uint32_t registerCount(const SpirvModule& module, uint32_t typeId) { return registers(module, typeId, 0); }

ResourceUsage analyzeResourceUsage(const SpirvModule& module, std::span<const Instruction> body,
                                   const std::vector<std::vector<uint32_t>>& operands, Stage stage) {
    ResourceUsage usage;
    std::set<uint32_t> seenVariables;
    std::set<std::pair<uint32_t, uint32_t>> seenMembers; // (variable, member) of uniform blocks
    std::set<std::pair<uint32_t, std::vector<uint32_t>>> seenPaths; // (variable, constant indices)
    constexpr uint32_t kWholeBlock = 0xFFFFFFFFu;

    for (size_t i = 0; i < body.size(); ++i) {
        const Instruction& in = body[i];
        for (size_t k = 0; k < operands[i].size(); ++k) {
            const uint32_t id = operands[i][k];
            const Instruction& variable = module.require(id, "operand");
            if (variable.opcode != spv::OpVariable) continue;
            const uint32_t storage = module.operand(variable, 0);
            if (storage == spv::StorageClassFunction || storage == spv::StorageClassPrivate) continue; // r# registers
            const uint32_t type = module.pointeeType(variable.resultType);
            const bool firstUse = seenVariables.insert(id).second;

            if (storage == spv::StorageClassInput) {
                if (!firstUse) continue;
                // A built-in input is one register in a pixel shader (it came through a
                // texcoord before ps3.0); vertex built-ins (vertex id) are no v# register.
                const bool builtIn = module.decoration(id, spv::DecorationBuiltIn).has_value();
                const uint32_t count = builtIn ? (stage == Stage::Fragment ? 1 : 0) : registerCount(module, type);
                if (count > 0) usage.inputs.push_back({count, i});
            } else if (storage == spv::StorageClassUniformConstant) {
                if (!firstUse) continue;
                if (const uint32_t count = samplerCount(module, type, 0); count > 0) usage.samplers.push_back({count, i});
            } else if (storage == spv::StorageClassStorageBuffer ||
                       (storage == spv::StorageClassUniform && blockStruct(module, type) != 0 &&
                        module.decoration(blockStruct(module, type), spv::DecorationBufferBlock))) {
                if (firstUse) usage.storageBuffers.push_back({1, i});
            } else if (storage == spv::StorageClassUniform || storage == spv::StorageClassPushConstant) {
                // Count the registers read: an access chain with constant indices names a
                // member, and within a struct member a part of it, as fxc allocated only
                // the constants a shader reads.
                const uint32_t block = blockStruct(module, type);
                const bool memberAccess = block == type && k == 0 &&
                                          (in.opcode == spv::OpAccessChain || in.opcode == spv::OpInBoundsAccessChain) &&
                                          operands[i].size() >= 2;
                std::vector<uint32_t> path;
                uint32_t reached = type;
                for (size_t j = 1; memberAccess && j < operands[i].size() && path.size() < kMaxTypeDepth; ++j) {
                    const std::optional<uint32_t> index = module.constantInteger(operands[i][j]);
                    const Instruction& container = module.require(reached, "type");
                    if (!index) break;
                    if (container.opcode == spv::OpTypeStruct) {
                        if (*index >= module.operandCount(container)) break;
                        reached = module.operand(container, *index);
                    } else {
                        break; // an array (fxc gives it one contiguous range), a vector or a matrix: counted whole
                    }
                    path.push_back(*index);
                }
                if (!path.empty()) {
                    if (seenMembers.contains({id, kWholeBlock})) continue;
                    // A part already counted, or inside one, is not counted again.
                    bool covered = false;
                    for (size_t length = 1; length <= path.size() && !covered; ++length)
                        covered = seenPaths.contains({id, std::vector<uint32_t>(path.begin(), path.begin() + long(length))});
                    if (covered) continue;
                    seenPaths.insert({id, path});
                    if (path.size() == 1) seenMembers.insert({id, path[0]});
                    usage.uniformVectors.push_back({registerCount(module, reached), i});
                } else {
                    if (!seenMembers.insert({id, kWholeBlock}).second) continue;
                    // The whole block, less the members already counted.
                    uint32_t count = registerCount(module, type);
                    if (block == type) {
                        for (uint32_t m = 0; m < module.operandCount(module.require(block, "block")); ++m)
                            if (seenMembers.contains({id, m}))
                                count -= std::min(count, registerCount(module, module.operand(module.require(block, "block"), m)));
                    }
                    usage.uniformVectors.push_back({count, i});
                }
            }
        }
    }
    return usage;
}

} // namespace sw::tiers
