#include "sw/tiers/spirv_module.hpp"

#include "spirv_names.hpp"

#define SPV_ENABLE_UTILITY_CODE
#include <spirv/unified1/spirv.hpp>

#include <bit>

namespace sw::tiers {
namespace {

constexpr uint32_t kHeaderWords = 5;
constexpr uint32_t kSwappedMagic = 0x03022307u; // spv::MagicNumber read in the other byte order
// SPIR-V's universal limit on the id bound (spec, "Universal Limits").
constexpr uint32_t kMaxIdBound = 4194303;

std::string at(size_t offset) { return "word " + std::to_string(offset); }

} // namespace

SpirvModule::SpirvModule(std::span<const uint32_t> words) : words_(words) {
    if (words_.size() < kHeaderWords)
        throw InvalidSpirv("not a SPIR-V module: " + std::to_string(words_.size()) +
                           " words, the header alone needs 5");
    if (words_[0] != spv::MagicNumber) {
        if (words_[0] == kSwappedMagic)
            throw InvalidSpirv("SPIR-V module in the other byte order is not supported");
        throw InvalidSpirv("not a SPIR-V module: bad magic number");
    }
    const uint32_t major = (words_[1] >> 16) & 0xFF, minor = (words_[1] >> 8) & 0xFF;
    if (major != 1 || minor > 6)
        throw InvalidSpirv("unsupported SPIR-V version " + std::to_string(major) + "." + std::to_string(minor));
    bound_ = words_[3];
    if (bound_ == 0 || bound_ > kMaxIdBound)
        throw InvalidSpirv("id bound " + std::to_string(bound_) + " is out of range");
    parseInstructions();
    indexModule();
}

void SpirvModule::parseInstructions() {
    definitionIndex_.assign(bound_, 0);
    uint32_t line = 0, file = 0;
    for (size_t offset = kHeaderWords; offset < words_.size();) {
        Instruction in;
        in.offset = offset;
        in.opcode = words_[offset] & 0xFFFFu;
        in.wordCount = words_[offset] >> 16;
        if (in.wordCount == 0) throw InvalidSpirv("instruction at " + at(offset) + " has word count 0");
        if (in.wordCount > words_.size() - offset)
            throw InvalidSpirv("truncated module: " + opcodeName(in.opcode) + " at " + at(offset) + " needs " +
                               std::to_string(in.wordCount) + " words, " + std::to_string(words_.size() - offset) +
                               " left");
        bool hasResult = false, hasType = false;
        spv::HasResultAndType(static_cast<spv::Op>(in.opcode), &hasResult, &hasType);
        const uint32_t needed = 1 + (hasType ? 1 : 0) + (hasResult ? 1 : 0);
        if (in.wordCount < needed)
            throw InvalidSpirv(opcodeName(in.opcode) + " at " + at(offset) + " is too short");
        uint32_t next = 1;
        if (hasType) in.resultType = words_[offset + next++];
        if (hasResult) in.resultId = words_[offset + next++];
        in.firstOperand = next;
        if (hasType && (in.resultType == 0 || in.resultType >= bound_))
            throw InvalidSpirv(opcodeName(in.opcode) + " at " + at(offset) + ": type id %" +
                               std::to_string(in.resultType) + " out of bound " + std::to_string(bound_));
        if (hasResult) {
            if (in.resultId == 0 || in.resultId >= bound_)
                throw InvalidSpirv(opcodeName(in.opcode) + " at " + at(offset) + ": result id %" +
                                   std::to_string(in.resultId) + " out of bound " + std::to_string(bound_));
            if (definitionIndex_[in.resultId] != 0)
                throw InvalidSpirv("id %" + std::to_string(in.resultId) + " is defined twice (" + at(offset) + ")");
            definitionIndex_[in.resultId] = static_cast<uint32_t>(instructions_.size() + 1);
        }
        // Debug lines: an OpLine holds until the next OpLine, an OpNoLine or the end of a block.
        if (in.opcode == spv::OpLine && in.wordCount >= 3) {
            file = words_[offset + 1];
            line = words_[offset + 2];
        } else if (in.opcode == spv::OpNoLine || in.opcode == spv::OpFunctionEnd) {
            line = file = 0;
        }
        in.line = line;
        in.fileStringId = file;
        switch (in.opcode) {
        case spv::OpBranch: case spv::OpBranchConditional: case spv::OpSwitch: case spv::OpReturn:
        case spv::OpReturnValue: case spv::OpKill: case spv::OpUnreachable: case spv::OpTerminateInvocation:
            line = file = 0;
            break;
        default: break;
        }
        instructions_.push_back(in);
        offset += in.wordCount;
    }
}

void SpirvModule::indexModule() {
    bool insideFunction = false;
    for (const Instruction& in : instructions_) {
        switch (in.opcode) {
        case spv::OpEntryPoint: {
            EntryPoint entry;
            entry.executionModel = operand(in, 0);
            entry.functionId = operand(in, 1);
            entry.name = literalString(in, 2);
            entryPoints_.push_back(std::move(entry));
            break;
        }
        case spv::OpDecorate:
            decorations_.push_back({operand(in, 0), kNoMember, operand(in, 1),
                                    operandCount(in) > 2 ? operand(in, 2) : 0});
            break;
        case spv::OpMemberDecorate:
            decorations_.push_back({operand(in, 0), operand(in, 1), operand(in, 2),
                                    operandCount(in) > 3 ? operand(in, 3) : 0});
            break;
        case spv::OpFunction:
            if (insideFunction) throw InvalidSpirv("OpFunction at " + at(in.offset) + " inside another function");
            insideFunction = true;
            break;
        case spv::OpFunctionEnd:
            if (!insideFunction) throw InvalidSpirv("OpFunctionEnd at " + at(in.offset) + " outside a function");
            insideFunction = false;
            break;
        default: break;
        }
    }
    if (insideFunction) throw InvalidSpirv("truncated module: the last function has no OpFunctionEnd");
}

uint32_t SpirvModule::operandCount(const Instruction& instruction) const {
    return instruction.wordCount > instruction.firstOperand ? instruction.wordCount - instruction.firstOperand : 0;
}

uint32_t SpirvModule::operand(const Instruction& instruction, uint32_t index) const {
    if (index >= operandCount(instruction))
        throw InvalidSpirv(opcodeName(instruction.opcode) + " at " + at(instruction.offset) + " lacks operand " +
                           std::to_string(index));
    return words_[instruction.offset + instruction.firstOperand + index];
}

const Instruction* SpirvModule::definition(uint32_t id) const {
    if (id >= bound_ || definitionIndex_[id] == 0) return nullptr;
    return &instructions_[definitionIndex_[id] - 1];
}

const Instruction& SpirvModule::require(uint32_t id, std::string_view what) const {
    const Instruction* found = definition(id);
    if (!found)
        throw InvalidSpirv(std::string(what) + " %" + std::to_string(id) +
                           (id >= bound_ ? " is out of bound " + std::to_string(bound_) : " is never defined"));
    return *found;
}

std::string SpirvModule::literalString(const Instruction& instruction, uint32_t index) const {
    std::string text;
    for (uint32_t i = index; i < operandCount(instruction); ++i) {
        const uint32_t word = operand(instruction, i);
        for (int byte = 0; byte < 4; ++byte) {
            const char c = static_cast<char>((word >> (8 * byte)) & 0xFF);
            if (c == '\0') return text;
            text.push_back(c);
        }
    }
    throw InvalidSpirv(opcodeName(instruction.opcode) + " at " + at(instruction.offset) +
                       ": literal string is not terminated");
}

std::span<const Instruction> SpirvModule::functionBody(uint32_t functionId) const {
    const Instruction& function = require(functionId, "function");
    if (function.opcode != spv::OpFunction) throw InvalidSpirv("%" + std::to_string(functionId) + " is no function");
    const size_t begin = indexOf(function);
    for (size_t end = begin + 1; end < instructions_.size(); ++end)
        if (instructions_[end].opcode == spv::OpFunctionEnd)
            return std::span<const Instruction>(instructions_).subspan(begin, end - begin + 1);
    throw InvalidSpirv("function %" + std::to_string(functionId) + " has no OpFunctionEnd");
}

size_t SpirvModule::indexOf(const Instruction& instruction) const {
    return static_cast<size_t>(&instruction - instructions_.data());
}

std::optional<uint32_t> SpirvModule::decoration(uint32_t id, uint32_t decorationKind) const {
    for (const Decoration& d : decorations_)
        if (d.target == id && d.member == kNoMember && d.decoration == decorationKind) return d.value;
    return std::nullopt;
}

std::optional<uint32_t> SpirvModule::memberDecoration(uint32_t structId, uint32_t member,
                                                      uint32_t decorationKind) const {
    for (const Decoration& d : decorations_)
        if (d.target == structId && d.member == member && d.decoration == decorationKind) return d.value;
    return std::nullopt;
}

std::string SpirvModule::fileName(uint32_t stringId) const {
    const Instruction* string = definition(stringId);
    if (!string || string->opcode != spv::OpString) return {};
    return literalString(*string, 0);
}

std::string SpirvModule::extInstSetName(uint32_t setId) const {
    const Instruction& set = require(setId, "extended instruction set");
    if (set.opcode != spv::OpExtInstImport) throw InvalidSpirv("%" + std::to_string(setId) + " is no OpExtInstImport");
    return literalString(set, 0);
}

bool SpirvModule::isConstant(uint32_t id) const {
    const Instruction* def = definition(id);
    if (!def) return false;
    switch (def->opcode) {
    case spv::OpConstant: case spv::OpConstantTrue: case spv::OpConstantFalse: case spv::OpConstantComposite:
    case spv::OpConstantNull: case spv::OpSpecConstant: case spv::OpSpecConstantTrue:
    case spv::OpSpecConstantFalse: case spv::OpSpecConstantComposite:
        return true;
    default: return false;
    }
}

std::optional<uint32_t> SpirvModule::constantInteger(uint32_t id) const {
    const Instruction* def = definition(id);
    if (!def || (def->opcode != spv::OpConstant && def->opcode != spv::OpSpecConstant)) return std::nullopt;
    const Instruction& type = require(def->resultType, "constant type");
    if (type.opcode != spv::OpTypeInt) return std::nullopt;
    return operand(*def, 0);
}

std::optional<double> SpirvModule::constantFloat(uint32_t id) const {
    const Instruction* def = definition(id);
    if (!def) return std::nullopt;
    if (def->opcode == spv::OpConstantNull) return 0.0;
    if (def->opcode != spv::OpConstant && def->opcode != spv::OpSpecConstant) return std::nullopt;
    const Instruction& type = require(def->resultType, "constant type");
    if (type.opcode != spv::OpTypeFloat || operandCount(type) < 1 || operand(type, 0) != 32) return std::nullopt;
    return static_cast<double>(std::bit_cast<float>(operand(*def, 0)));
}

bool SpirvModule::isConstantEqualTo(uint32_t id, double value) const {
    const Instruction* def = definition(id);
    if (!def) return false;
    if (def->opcode == spv::OpConstantComposite) {
        // Components were defined before the composite, so this recursion ends.
        for (uint32_t i = 0; i < operandCount(*def); ++i) {
            const uint32_t component = operand(*def, i);
            const Instruction* componentDef = definition(component);
            if (!componentDef || componentDef->offset >= def->offset || !isConstantEqualTo(component, value))
                return false;
        }
        return operandCount(*def) > 0;
    }
    const std::optional<double> scalar = constantFloat(id);
    return scalar && *scalar == value;
}

std::optional<uint32_t> SpirvModule::storageClassOfVariable(uint32_t variableId) const {
    const Instruction* def = definition(variableId);
    if (!def) return std::nullopt;
    if (def->opcode == spv::OpVariable || def->opcode == spv::OpTypePointer) return operand(*def, 0);
    return std::nullopt;
}

uint32_t SpirvModule::pointeeType(uint32_t pointerTypeId) const {
    const Instruction& pointer = require(pointerTypeId, "pointer type");
    if (pointer.opcode != spv::OpTypePointer)
        throw InvalidSpirv("%" + std::to_string(pointerTypeId) + " is no pointer type");
    return operand(pointer, 1);
}

} // namespace sw::tiers
