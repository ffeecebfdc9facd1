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
    kRampShading = 1u << 4, // shaders/ramp.*: the falloff ramp instead of Blinn-Phong
    kVertexSway = 1u << 5,  // shaders/include/sway.glsl: vertices swing from a time uniform
    kUnlitShading = 1u << 6, // shaders/unlit.*: KHR_materials_unlit, the base colour without light
};

struct FeatureInfo {
    Feature bit;
    const char* define;
    bool vertexReads;  // the vertex stage changes with it (it passes UVs, tangents)
    bool ps11Has;      // ps1.1 has the slots for it
    bool fragmentReads = true; // the fragment stage changes with it
};

// The one table of features: the shaders' #if blocks use these names.
inline constexpr FeatureInfo kFeatures[] = {
    {kBaseColorMap, "HAS_BASE_COLOR_MAP", true, true},
    {kNormalMap, "HAS_NORMAL_MAP", true, true}, // ps1.1: dot3 bump mapping, no normalize needed
    // ps1.1: the emissive map would need a third live temporary (tierc); the factor stays.
    {kEmissiveMap, "HAS_EMISSIVE_MAP", true, false},
    {kAlphaMask, "ALPHA_MASK", false, true},
    {kRampShading, "RAMP_SHADING", true, true},
    {kVertexSway, "VERTEX_SWAY", true, true, false}, // a vertex-stage effect: every pixel shader ignores it
    {kUnlitShading, "UNLIT_SHADING", true, true},
};

// How many point lights the lit fragment shader of a tier adds per pixel: ps3.0 loops
// over a fixed count, ps2.0 has slots for one, ps1.1 one from its falloff volume in its
// one-pass lighting (none where an alpha-masked normal map leaves it no texture read) and
// none in its multipass lighting (it adds them in passes of their own); the ramp and
// unlit shaders none. A draw's variant takes the count of lights that reach it (light_sets.hpp),
// clamped to this: the count is compiled in, not read from a uniform, because a branch on
// a uniform value makes lavapipe recompile the shader whenever the value changes (its
// uniform inlining).
uint32_t pointLightSlots(tiers::Tier tier, uint32_t features = 0, bool ps11Multipass = false);

struct VariantKey {
    tiers::Tier tier = tiers::Tier::PS30;
    uint32_t features = 0;
    uint32_t pointLights = 0; // POINT_LIGHTS, clamped to pointLightSlots; ps3.0's vertex stage ignores it
    // SPOT_LIGHTS: some of those lights are spots. Only ps3.0's fragment stage applies
    // cones (ps2.0 lights a spot as a point), so every other stage drops the bit.
    bool spotLights = false;
    // PS11_MULTIPASS: ps1.1's multipass lighting adds the nearest point lights and a normal
    // map's highlight in passes of their own, so the lit vertex stage leaves them out.
    // Only that stage of ps1.1's Blinn-Phong sees it.
    bool ps11Multipass = false;

    // The features `stage` sees at this tier; the rest are dropped from its key.
    uint32_t featuresFor(shader::Stage stage) const;
    std::vector<shader::Define> defines(shader::Stage stage) const;
    // Bit i: the lit vertex shader reads attribute location i (shaders/include/features.glsl).
    uint32_t litVertexAttributes() const;
    auto operator<=>(const VariantKey&) const = default;
};

// The features a material asks for (a texture it has, its alpha mode).
uint32_t materialFeatures(const scene::Scene& scene, int material);

// "HAS_NORMAL_MAP|ALPHA_MASK", or "no features", for names and messages.
std::string featureNames(uint32_t features);

} // namespace sw::render
