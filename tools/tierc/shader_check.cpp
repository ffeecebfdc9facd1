#include "shader_check.hpp"

#include "tier_stage.hpp"

#include <stdexcept>

namespace sw::tierc {

std::vector<uint32_t> compileVariant(const ShaderVariant& variant, tiers::Stage& stageOut) {
    shader::CompileOptions options;
    options.stage = variant.stage ? shader::toCompilerStage(*variant.stage) : shader::stageFromPath(variant.file);
    options.defines = variant.defines;
    options.includeDirs = variant.includeDirs;
    options.includeDirs.push_back(variant.file.parent_path());
    options.optimize = true;  // the SPIR-V the renderer loads
    options.debugLines = true; // so violations can name source lines
    stageOut = shader::toTierStage(options.stage);
    const std::string source = shader::readTextFile(variant.file);
    return shader::compileSource(source, variant.displayName.empty() ? variant.file.string() : variant.displayName,
                                 options);
}

shader::Define parseDefine(const std::string& text) {
    const size_t equals = text.find('=');
    shader::Define define{text.substr(0, equals), equals == std::string::npos ? "" : text.substr(equals + 1)};
    if (define.name.empty()) throw std::invalid_argument("define '" + text + "' has no name");
    return define;
}

} // namespace sw::tierc
