#pragma once
// --tier, --profile, --target-fps and --recalibrate, shared by every command that renders.
#include "auto_front.hpp"
#include "render_world.hpp"
#include "scene_renderer.hpp"
#include "shader_library.hpp"

#include "sw/tiers/tier.hpp"

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace sw::game {

struct TierOptions {
    std::string tier = "ps3.0"; // ps1.1 | ps2.0 | ps3.0 | auto
    std::string profile;        // geforce4 | geforcefx | geforce6: clamps the highest tier
    double targetFps = 60.0;
    bool recalibrate = false; // auto measures even when the cache holds a front
    // Axes the command line fixed (--ps11-lighting, --render-scale): auto keeps them.
    bool ps11LightingGiven = false;
    bool renderScaleGiven = false;
};

void addTierOptions(CLI::App& command, TierOptions& options);

// The highest tier the profile allows (ps3.0 without one); a request above it is
// refused with a message (std::runtime_error).
tiers::Tier highestAllowedTier(const TierOptions& options);

struct TierChoice {
    render::RenderSettings settings; // the base settings at the chosen tier, ps1.1 lighting and render scale
    std::optional<AutoFront> front;  // what auto measured (or read from its cache)
};

// The configuration to render `world` at. A named tier keeps the base settings. Auto
// measures every candidate configuration (auto_calibration.hpp), or reads them from the
// cache in the context's cache folder keyed by `scene` (which names the scene and its
// file's fingerprint), prints the front and chooses from it (auto_front.hpp).
TierChoice chooseConfiguration(const TierOptions& options, vk::Context& context, render::ShaderLibrary& shaders,
                               const render::RenderWorld& world, const render::RenderSettings& base, const std::string& scene);

} // namespace sw::game
