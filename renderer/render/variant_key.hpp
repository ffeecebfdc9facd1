#pragma once
// What selects a shader variant: the tier plus the material's optional features.
// Each stage only sees the feature bits it reads (a mask per stage and tier), so a
// vertex shader compiles once for materials that differ only in their fragment features.
#include "scene.hpp"
#include "shader_compiler.hpp"

#include "sw/tiers/tier.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace sw::render {

enum Feature : uint32_t {
    kBaseColorMap = 1u << 0,
    kNormalMap = 1u << 1,
    kEmissiveMap = 1u << 2,
    kAlphaMask = 1u << 3,
};

struct FeatureInfo {
    Feature bit;
    const char* define;
    bool vertexReads;  // the vertex stage changes with it (it passes UVs, tangents)
    bool ps11Has;      // ps1.1 has the slots for it
};

// The one table of features: the shaders' #if blocks use these names.
inline constexpr FeatureInfo kFeatures[] = {
    {kBaseColorMap, "HAS_BASE_COLOR_MAP", true, true},
    {kNormalMap, "HAS_NORMAL_MAP", true, true}, // ps1.1: dot3 bump mapping, no normalize needed
    // ps1.1: the emissive map would need a third live temporary (tierc); the factor stays.
    {kEmissiveMap, "HAS_EMISSIVE_MAP", true, false},
    {kAlphaMask, "ALPHA_MASK", false, true},
};

struct VariantKey {
    tiers::Tier tier = tiers::Tier::PS30;
    uint32_t features = 0;

    // The features `stage` sees at this tier; the rest are dropped from its key.
    uint32_t featuresFor(shader::Stage stage) const;
    std::vector<shader::Define> defines(shader::Stage stage) const;
    // Bit i: the lit vertex shader reads attribute location i (shaders/include/features.glsl).
    uint32_t litVertexAttributes() const;
    bool operator<(const VariantKey& other) const {
        return tier != other.tier ? tier < other.tier : features < other.features;
    }
};

// The features a material asks for (a texture it has, its alpha mode).
uint32_t materialFeatures(const scene::Scene& scene, int material);

// "HAS_NORMAL_MAP|ALPHA_MASK", or "no features", for names and messages.
std::string featureNames(uint32_t features);

} // namespace sw::render
