#include "sims_shaders.hpp"

#include "spirv_cache.hpp"

#include <cstdlib>
#include <map>
#include <memory>
#include <mutex>

namespace sw::sims {

std::filesystem::path shaderRoot() {
    if (const char* root = std::getenv("SW_SOURCE_ROOT"); root && *root) return std::filesystem::path(root) / "shaders";
    return std::filesystem::path(SW_DEFAULT_SOURCE_ROOT) / "shaders";
}

std::vector<uint32_t> compileSimsShader(const std::filesystem::path& cacheDirectory, const std::string& file,
                                        const std::vector<shader::Define>& defines) {
    // One cache per folder, made the first time a shader is compiled into it.
    static std::mutex mutex;
    static std::map<std::filesystem::path, std::unique_ptr<shader::SpirvCache>> caches;
    const std::filesystem::path folder = cacheDirectory.empty() ? shader::SpirvCache::defaultDirectory() : cacheDirectory;
    std::lock_guard lock(mutex);
    auto& cache = caches[folder];
    if (!cache) cache = std::make_unique<shader::SpirvCache>(folder);
    shader::CompileOptions options;
    options.stage = shader::Stage::Compute;
    options.defines = defines;
    options.includeDirs = {shaderRoot()};
    return cache->compileFile(shaderRoot() / "sims" / file, options).spirv;
}

} // namespace sw::sims
