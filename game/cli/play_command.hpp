#pragma once
// `sweetwater [--tier T] ...`: the game. In a window it is played with keyboard and
// mouse; with --headless, or when there is no display, it plays a replay (the bundled
// demo by default) and can write screenshots and a summary.
#include "post_effect_options.hpp"
#include "tier_selection.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace sw::game {

struct PlayCommandOptions {
    TierOptions tiers;
    bool headless = false;
    std::string replay;  // default: the bundled demo
    std::string record;  // windowed play: write the inputs to this replay file
    std::string summary;
    std::vector<std::string> screenshotEvery; // N DIR
    uint32_t width = 1280, height = 720;
    std::string device;
    bool validation = false;
    bool vsync = true;
    uint64_t maxSteps = 0; // in a window: quit after this many steps (0: play on)
    uint32_t stepsPerFrame = 0;  // in a window: fixed steps per frame instead of the clock (a test aid)
    std::string windowScreenshot; // in a window: write the last frame as the window shows it
    std::string switchTier;       // in a window, test aid: "N:TIER"
    PostEffectFlags post;
    bool frameGraph = false;      // print a frame's graph
    uint64_t toggleVsync = 0;     // in a window, test aid: the step at which vsync flips
    std::string settingsFile;     // default: the XDG config location
    bool sound = true;
    // Set by addPlayOptions: whether a flag was given, so the settings file fills in the rest.
    const CLI::Option* tierFlag = nullptr;
    const CLI::Option* widthFlag = nullptr;
    const CLI::Option* heightFlag = nullptr;
    const CLI::Option* vsyncFlag = nullptr;
};

void addPlayOptions(CLI::App& app, PlayCommandOptions& options);
int runPlay(const PlayCommandOptions& options);

} // namespace sw::game
