#pragma once
// Shader modules by variant: each (file, stage, defines) compiles once through the
// SPIR-V cache and becomes one VkShaderModule for the life of the library.
#include "context.hpp"
#include "spirv_cache.hpp"

#include <map>

namespace sw::render {

struct ShaderVariant {
    std::string file; // relative to the shader root
    shader::Stage stage = shader::Stage::Fragment;
    std::vector<shader::Define> defines;
    std::string key() const;
};

struct LoadedShader {
    vk::ShaderModule module;
    std::vector<uint32_t> spirv; // kept so the tier analyzer can read what the pipeline uses
};

class ShaderLibrary {
public:
    ShaderLibrary(const vk::Device& device, std::filesystem::path shaderRoot, std::filesystem::path cacheDirectory);

    const LoadedShader& get(const ShaderVariant& variant);
    size_t compiledCount() const { return shaders_.size(); }
    const std::filesystem::path& root() const { return root_; }

private:
    const vk::Device& device_;
    std::filesystem::path root_;
    shader::SpirvCache cache_;
    std::map<std::string, LoadedShader> shaders_;
};

// Where shaders/ and assets/ are: $SW_SOURCE_ROOT, else the folder baked in at build time.
std::filesystem::path sourceRoot();

} // namespace sw::render
