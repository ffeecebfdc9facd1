#include "shader_library.hpp"

#include "check.hpp"
#include "tier_stage.hpp"

#include "sw/tiers/analyzer.hpp"
#include "sw/tiers/profiles.hpp"
#include "sw/tiers/report_format.hpp"

#include <cstdlib>

namespace sw::render {

std::string ShaderVariant::key() const {
    std::string text = file + "|" + shader::stageName(stage) + "|" + std::string(tiers::tierName(tier));
    for (const auto& define : defines) text += "|" + define.name + "=" + define.value;
    return text;
}

std::filesystem::path sourceRoot() {
    if (const char* root = std::getenv("SW_SOURCE_ROOT"); root && *root) return root;
    return SW_DEFAULT_SOURCE_ROOT;
}

void verifyTier(const std::vector<uint32_t>& spirv, const ShaderVariant& variant, const std::string& shaderName) {
    const tiers::Report report = tiers::analyze(spirv, shader::toTierStage(variant.stage), variant.tier);
    if (report.verdict() == tiers::Verdict::Fits) return;
    std::string message = shaderName + " does not fit " + report.model + ":";
    for (const auto& violation : report.violations)
        message += "\n  " + tiers::formatViolation(violation, report.model, shaderName);
    throw TierViolation(message);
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
    options.defines.push_back({"TIER", std::to_string(tiers::tierDefineValue(variant.tier))});
    options.includeDirs = {root_};
    auto compiled = cache_.compileFile(root_ / variant.file, options);
    verifyTier(compiled.spirv, variant, (root_ / variant.file).string());

    VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    info.codeSize = compiled.spirv.size() * sizeof(uint32_t);
    info.pCode = compiled.spirv.data();
    VkShaderModule module = VK_NULL_HANDLE;
    vk::check(vkCreateShaderModule(device_.get(), &info, nullptr, &module), "vkCreateShaderModule");
    device_.setName(module, key);
    auto [it, inserted] =
        shaders_.emplace(key, LoadedShader{vk::ShaderModule(device_.get(), module), vk::spirvHash(compiled.spirv)});
    return it->second;
}

} // namespace sw::render
