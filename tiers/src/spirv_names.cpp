#include "spirv_names.hpp"

#include "spirv_names.inc" // generated from spirv.hpp and GLSL.std.450.h

#include <algorithm>
#include <array>
#include <string_view>
#include <utility>

namespace sw::tiers {
namespace {

using NameEntry = std::pair<uint32_t, std::string_view>;

constexpr NameEntry kOpcodeNames[] = {SW_SPIRV_OPCODE_NAMES};
constexpr NameEntry kGlslStd450Names[] = {SW_GLSL_STD_450_NAMES};

template <size_t N>
const std::string_view* find(const NameEntry (&table)[N], uint32_t value) {
    const auto* found = std::find_if(std::begin(table), std::end(table),
                                     [value](const NameEntry& entry) { return entry.first == value; });
    return found == std::end(table) ? nullptr : &found->second;
}

} // namespace

std::string opcodeName(uint32_t opcode) {
    const std::string_view* name = find(kOpcodeNames, opcode);
    return name ? std::string(*name) : "Op#" + std::to_string(opcode);
}

std::string glslStd450Name(uint32_t instruction) {
    const std::string_view* name = find(kGlslStd450Names, instruction);
    return name ? std::string(*name) : "#" + std::to_string(instruction);
}

} // namespace sw::tiers
