#pragma once
// shaders/variants.txt: which (shader, tiers, feature set) variants must fit.
//   SHADER TIERS [DEFINE...]
// SHADER is relative to shaders/, TIERS a comma-separated list (ps1.1,ps2.0,ps3.0),
// each DEFINE NAME or NAME=VALUE. '#' starts a comment; blank lines are skipped.
#include "shader_compiler.hpp"
#include "sw/tiers/tier.hpp"

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace sw::tierc {

struct VariantLine {
    int lineNumber = 0;
    std::string shader; // relative to shaders/
    std::vector<tiers::Tier> tiers;
    std::vector<shader::Define> defines;
};

// A malformed line; what() is "FILE:LINE: problem".
class VariantsFileError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

std::vector<VariantLine> parseVariants(std::string_view text, const std::string& fileName);

} // namespace sw::tierc
