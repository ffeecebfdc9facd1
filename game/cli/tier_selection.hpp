#pragma once
// --tier, --profile and --target-fps, shared by every command that renders.
#include "render_world.hpp"
#include "scene_renderer.hpp"
#include "shader_library.hpp"

#include "sw/tiers/tier.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace sw::game {

struct TierOptions {
    std::string tier = "ps3.0"; // ps1.1 | ps2.0 | ps3.0 | auto
    std::string profile;        // geforce4 | geforcefx | geforce6: clamps the highest tier
    double targetFps = 60.0;
};

void addTierOptions(CLI::App& command, TierOptions& options);

// The highest tier the profile allows (ps3.0 without one); a request above it is
// refused with a message (std::runtime_error).
tiers::Tier highestAllowedTier(const TierOptions& options);

// The tier to render `world` at. For auto: the highest allowed tier whose measured GPU
// frame time fits the target, after a few calibration frames per tier, highest first;
// prints what it chose and why.
tiers::Tier chooseTier(const TierOptions& options, vk::Context& context, render::ShaderLibrary& shaders,
                       const render::RenderWorld& world, const render::RenderSettings& base);

} // namespace sw::game
