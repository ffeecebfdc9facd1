#include "sims_shaders.hpp"

#include "spirv_cache.hpp"

#include <cstdlib>

namespace sw::sims {

std::filesystem::path shaderRoot() {
    if (const char* root = std::getenv("SW_SOURCE_ROOT"); root && *root) return std::filesystem::path(root) / "shaders";
    return std::filesystem::path(SW_DEFAULT_SOURCE_ROOT) / "shaders";
}

std::vector<uint32_t> compileSimsShader(const std::string& file, const std::vector<shader::Define>& defines) {
    static shader::SpirvCache cache(shader::SpirvCache::defaultDirectory());
    shader::CompileOptions options;
    options.stage = shader::Stage::Compute;
    options.defines = defines;
    options.includeDirs = {shaderRoot()};
    return cache.compileFile(shaderRoot() / "sims" / file, options).spirv;
}

} // namespace sw::sims
