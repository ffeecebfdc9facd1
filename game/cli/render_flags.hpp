#pragma once
// The flags every command that renders takes, added by one helper: the output size, the
// tier (--tier, --profile, --target-fps), --ps11-lighting, a flag per post effect, vsync,
// the frames in flight, the device and its memory, validation, the cache folder and --frame-graph.
#include "post_effect_options.hpp"
#include "tier_selection.hpp"

#include "context.hpp"
#include "render_settings.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace sw::game {

struct RenderFlags {
    render::RenderSettings settings; // size, frames in flight and vsync as given (the tier is chosen later)
    TierOptions tiers;
    PostEffectFlags post;
    std::string device;
    uint32_t deviceMemoryMib = 0; // --device-memory: each heap at most this (0: the driver's)
    bool validation = false;
    std::string cacheDir;
    bool frameGraph = false;
    // Whether the flag was given on the command line (the game's settings file fills in the rest).
    bool given(const char* flag) const;
    CLI::App* command = nullptr;
};

void addRenderFlags(CLI::App& command, RenderFlags& flags);
// The Vulkan context the flags ask for (windowed: with the window system's extensions).
vk::ContextOptions contextOptions(const RenderFlags& flags, std::vector<const char*> windowExtensions = {});
// The settings as given, with the post effects the flags switch on.
render::RenderSettings renderSettings(const RenderFlags& flags);

} // namespace sw::game
