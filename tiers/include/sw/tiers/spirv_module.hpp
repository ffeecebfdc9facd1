#pragma once
// A read-only view of a SPIR-V module: the instruction stream, definitions by id, the
// entry points, decorations and debug lines. Every word comes from outside, so the
// constructor checks the structure and every accessor checks what it reads; a bad
// module throws InvalidSpirv, it never reads out of bounds.
#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace sw::tiers {

class InvalidSpirv : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct Instruction {
    uint32_t opcode = 0;
    uint32_t wordCount = 0;
    size_t offset = 0;            // index of the instruction's first word in the module
    uint32_t resultType = 0;      // 0 when the opcode has none
    uint32_t resultId = 0;        // 0 when the opcode has none
    uint32_t firstOperand = 1;    // index, inside the instruction, of the first operand after type and result
    uint32_t line = 0;            // from the OpLine in effect, 0 when unknown
    uint32_t fileStringId = 0;    // the OpString naming the file of `line`
};

struct EntryPoint {
    uint32_t executionModel = 0;
    uint32_t functionId = 0;
    std::string name;
};

class SpirvModule {
public:
    explicit SpirvModule(std::span<const uint32_t> words); // throws InvalidSpirv

    uint32_t bound() const { return bound_; }
    std::span<const Instruction> instructions() const { return instructions_; }
    const std::vector<EntryPoint>& entryPoints() const { return entryPoints_; }

    // Operands after the result id (or after the opcode word when there is none).
    uint32_t operandCount(const Instruction& instruction) const;
    uint32_t operand(const Instruction& instruction, uint32_t index) const; // throws when missing

    // The instruction defining `id`, or nullptr when the id is out of bound or undefined.
    const Instruction* definition(uint32_t id) const;
    const Instruction& require(uint32_t id, std::string_view what) const; // throws when missing

    // A literal string operand starting at operand `index`; throws when it is not terminated.
    std::string literalString(const Instruction& instruction, uint32_t index) const;

    // The body of a function, OpFunction to OpFunctionEnd; throws when it is not one.
    std::span<const Instruction> functionBody(uint32_t functionId) const;
    // Index, in instructions(), of an instruction obtained from this module.
    size_t indexOf(const Instruction& instruction) const;

    std::optional<uint32_t> decoration(uint32_t id, uint32_t decoration) const;   // its first literal, or 0
    std::optional<uint32_t> memberDecoration(uint32_t structId, uint32_t member, uint32_t decoration) const;

    std::string fileName(uint32_t stringId) const; // "" when the id is no OpString
    std::string extInstSetName(uint32_t setId) const;

    // Scalar constants (OpConstant and friends, spec constants with their default).
    bool isConstant(uint32_t id) const;
    std::optional<uint32_t> constantInteger(uint32_t id) const;
    std::optional<double> constantFloat(uint32_t id) const; // 32-bit floats only
    // A scalar or composite constant all of whose components equal `value`.
    bool isConstantEqualTo(uint32_t id, double value) const;

    // Storage class of a variable, or of a pointer type; nullopt when `id` is neither.
    std::optional<uint32_t> storageClassOfVariable(uint32_t variableId) const;
    // The type a pointer type points to; throws when `pointerTypeId` is no pointer type.
    uint32_t pointeeType(uint32_t pointerTypeId) const;

private:
    struct Decoration {
        uint32_t target;
        uint32_t member; // kNoMember for OpDecorate
        uint32_t decoration;
        uint32_t value;
    };
    static constexpr uint32_t kNoMember = 0xFFFFFFFFu;

    void parseInstructions();
    void indexModule();

    std::span<const uint32_t> words_;
    uint32_t bound_ = 0;
    std::vector<Instruction> instructions_;
    std::vector<uint32_t> definitionIndex_; // per id: index into instructions_ + 1, 0 when undefined
    std::vector<EntryPoint> entryPoints_;
    std::vector<Decoration> decorations_;
};

} // namespace sw::tiers
