#pragma once
// One variant: compile a GLSL file with its defines, then analyze it at each tier.
#include "shader_compiler.hpp"
#include "sw/tiers/analyzer.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sw::tierc {

struct ShaderVariant {
    std::filesystem::path file;              // where to read it
    std::string displayName;                 // how messages name it (the OpLine file)
    std::optional<tiers::Stage> stage;       // from the extension when not given
    std::vector<shader::Define> defines;
    std::vector<std::filesystem::path> includeDirs;
};

// Compiles the variant (optimised, with line info) and returns its SPIR-V.
// Throws shader::CompileError naming the file and the problem.
std::vector<uint32_t> compileVariant(const ShaderVariant& variant, tiers::Stage& stageOut);

// "NAME" or "NAME=VALUE" -> Define; throws std::invalid_argument on an empty name.
shader::Define parseDefine(const std::string& text);

} // namespace sw::tierc
