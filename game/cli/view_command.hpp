#pragma once
// `sweetwater view FILE`: render any glTF model, in a window or headless to a PNG.
#include "post_effect_options.hpp"
#include "tier_selection.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace sw::game {

struct ViewOptions {
    std::string file;
    bool headless = false;
    std::string screenshot;
    uint32_t width = 1280;
    uint32_t height = 720;
    uint32_t frames = 0; // 0: until the window closes (windowed), 1 (headless)
    std::string device;
    bool validation = false;
    bool vsync = true;
    std::string cacheDir;
    uint32_t resizeCycles = 0;
    std::string summary; // JSON summary of a headless run
    TierOptions tiers;
    std::string effect; // a particle effect file to run at the model's centre
    PostEffectFlags post;
    bool frameGraph = false; // print the last frame's graph
    bool blood = false; // blood spray into the blood field on the receivers
};

void addViewCommand(CLI::App& app, ViewOptions& options);
int runView(const ViewOptions& options);

} // namespace sw::game
