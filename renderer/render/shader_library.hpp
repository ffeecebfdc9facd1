#pragma once
// Shader modules by variant: each (file, stage, defines) compiles once through the
// SPIR-V cache and becomes one VkShaderModule for the life of the library.
#include "context.hpp"
#include "spirv_cache.hpp"

#include "sw/tiers/tier.hpp"

#include <map>
#include <stdexcept>

namespace sw::render {

struct ShaderVariant {
    std::string file; // relative to the shader root
    shader::Stage stage = shader::Stage::Fragment;
    std::vector<shader::Define> defines;
    tiers::Tier tier = tiers::Tier::PS30; // compiled with TIER=11/20/30 and held to that tier
    std::string key() const;
};

// A variant that does not fit its tier. what() lists every violation, e.g.
// "shaders/lit.frag:42 [ps2.0] 77 arithmetic slots, at most 64". Never a silent fallback.
class TierViolation : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct LoadedShader {
    vk::ShaderModule module; // made only after the SPIR-V was proven to fit its tier
    uint64_t codeHash = 0;   // vk::spirvHash of its words: what a stored pipeline is keyed by
    vk::ShaderCode code() const { return {module.get(), codeHash}; }
};

// Throws TierViolation when the SPIR-V exceeds the variant's tier.
void verifyTier(const std::vector<uint32_t>& spirv, const ShaderVariant& variant, const std::string& shaderName);

class ShaderLibrary {
public:
    ShaderLibrary(const vk::Device& device, std::filesystem::path shaderRoot, std::filesystem::path cacheDirectory);

    const LoadedShader& get(const ShaderVariant& variant);
    const std::filesystem::path& root() const { return root_; }
    // Variants compiled so far: each keeps its module for the life of the library.
    size_t variantCount() const { return shaders_.size(); }

private:
    const vk::Device& device_;
    std::filesystem::path root_;
    shader::SpirvCache cache_;
    std::map<std::string, LoadedShader> shaders_;
};

// Where shaders/ and assets/ are: $SW_SOURCE_ROOT, else the folder baked in at build time.
std::filesystem::path sourceRoot();

} // namespace sw::render
