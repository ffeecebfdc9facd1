#include "shader_library.hpp"

#include "check.hpp"

#include <cstdlib>

namespace sw::render {

std::string ShaderVariant::key() const {
    std::string text = file + "|" + shader::stageName(stage);
    for (const auto& define : defines) text += "|" + define.name + "=" + define.value;
    return text;
}

std::filesystem::path sourceRoot() {
    if (const char* root = std::getenv("SW_SOURCE_ROOT"); root && *root) return root;
    return SW_DEFAULT_SOURCE_ROOT;
}

ShaderLibrary::ShaderLibrary(const vk::Device& device, std::filesystem::path shaderRoot,
                             std::filesystem::path cacheDirectory)
    : device_(device), root_(std::move(shaderRoot)), cache_(std::move(cacheDirectory)) {}

const LoadedShader& ShaderLibrary::get(const ShaderVariant& variant) {
    const std::string key = variant.key();
    if (auto it = shaders_.find(key); it != shaders_.end()) return it->second;

    shader::CompileOptions options;
    options.stage = variant.stage;
    options.defines = variant.defines;
    options.includeDirs = {root_};
    auto compiled = cache_.compileFile(root_ / variant.file, options);

    VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    info.codeSize = compiled.spirv.size() * sizeof(uint32_t);
    info.pCode = compiled.spirv.data();
    VkShaderModule module = VK_NULL_HANDLE;
    vk::check(vkCreateShaderModule(device_.get(), &info, nullptr, &module), "vkCreateShaderModule");
    device_.setName(module, key);
    auto [it, inserted] = shaders_.emplace(key, LoadedShader{vk::ShaderModule(device_.get(), module), std::move(compiled.spirv)});
    return it->second;
}

} // namespace sw::render
