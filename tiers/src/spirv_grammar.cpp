#include "spirv_grammar.hpp"

#include "spirv_names.hpp"

#include "spirv_operands.inc"

#include <string>
#include <string_view>
#include <unordered_map>

namespace sw::tiers {
namespace {

struct Layout {
    uint32_t opcode;
    const char* tokens;
};
constexpr Layout kLayouts[] = {SW_SPIRV_OPERAND_LAYOUTS};

struct EnumParameters {
    uint32_t kind;
    uint32_t value;
    const char* tokens;
};
constexpr EnumParameters kEnumParameters[] = {SW_SPIRV_ENUM_PARAMETERS};

const char* layoutOf(uint32_t opcode) {
    static const std::unordered_map<uint32_t, const char*> layouts = [] {
        std::unordered_map<uint32_t, const char*> map;
        for (const Layout& layout : kLayouts) map.emplace(layout.opcode, layout.tokens);
        return map;
    }();
    const auto it = layouts.find(opcode);
    return it == layouts.end() ? nullptr : it->second;
}

const char* parametersOf(uint32_t kind, uint32_t value) {
    for (const EnumParameters& parameters : kEnumParameters)
        if (parameters.kind == kind && parameters.value == value) return parameters.tokens;
    return nullptr;
}

class OperandWalker {
public:
    OperandWalker(const SpirvModule& module, const Instruction& instruction)
        : module_(module), instruction_(instruction), count_(module.operandCount(instruction)) {}

    std::vector<uint32_t> walk(std::string_view tokens) {
        walkTokens(tokens);
        return std::move(ids_);
    }

private:
    void walkTokens(std::string_view tokens) {
        while (!tokens.empty()) {
            const std::size_t end = tokens.find(' ');
            const std::string_view token = tokens.substr(0, end);
            tokens = end == std::string_view::npos ? std::string_view() : tokens.substr(end + 1);
            if (token.empty()) continue;
            const char quantifier = token.back();
            const std::string_view operand = quantifier == '?' || quantifier == '*' ? token.substr(0, token.size() - 1) : token;
            if (quantifier == '?') {
                if (more()) one(operand);
            } else if (quantifier == '*') {
                while (more()) one(operand);
            } else {
                one(operand);
            }
        }
    }

    bool more() const { return next_ < count_; }

    uint32_t word() {
        if (!more())
            throw InvalidSpirv(opcodeName(instruction_.opcode) + " at word " + std::to_string(instruction_.offset) +
                               " lacks operand " + std::to_string(next_));
        return module_.operand(instruction_, next_++);
    }

    void one(std::string_view operand) {
        switch (operand[0]) {
        case 'i': ids_.push_back(word()); return;
        case 'l': word(); return;
        case 's':
            for (uint32_t w = word();; w = word())
                if ((w & 0xFFu) == 0 || (w & 0xFF00u) == 0 || (w & 0xFF0000u) == 0 || (w & 0xFF000000u) == 0) return;
        case 'P': word(); ids_.push_back(word()); return;
        case 'Q': ids_.push_back(word()); word(); return;
        case 'R': ids_.push_back(word()); ids_.push_back(word()); return;
        case 'E':
        case 'B': {
            const uint32_t kind = static_cast<uint32_t>(std::stoul(std::string(operand.substr(1))));
            const uint32_t value = word();
            if (operand[0] == 'E') {
                if (const char* parameters = parametersOf(kind, value)) walkTokens(parameters);
                return;
            }
            // A bit enum's parameters follow in the order of its set bits, lowest first.
            for (uint32_t bit = 0; bit < 32; ++bit)
                if (value & (1u << bit))
                    if (const char* parameters = parametersOf(kind, 1u << bit)) walkTokens(parameters);
            return;
        }
        default: return;
        }
    }

    const SpirvModule& module_;
    const Instruction& instruction_;
    uint32_t count_;
    uint32_t next_ = 0;
    std::vector<uint32_t> ids_;
};

} // namespace

std::optional<std::vector<uint32_t>> grammarIdOperands(const SpirvModule& module, const Instruction& instruction) {
    const char* layout = layoutOf(instruction.opcode);
    if (!layout) return std::nullopt;
    return OperandWalker(module, instruction).walk(layout);
}

} // namespace sw::tiers
