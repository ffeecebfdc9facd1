#pragma once
// `sweetwater [--tier T] ...`: the game. In a window it is played with keyboard and
// mouse; with --headless, or when there is no display, it plays a replay (the bundled
// demo by default) and can write screenshots and a summary.
#include "render_flags.hpp"

#include <CLI/CLI.hpp>

#include <cstdint>
#include <optional>
#include <string>

namespace sw::game {

struct PlayCommandOptions {
    RenderFlags render;
    bool headless = false;
    std::string replay;  // default: the bundled demo
    std::string record;  // windowed play: write the inputs to this replay file
    std::string summary;
    std::vector<std::string> screenshotEvery; // N DIR
    uint64_t maxSteps = 0; // in a window: quit after this many steps (0: play on)
    uint32_t stepsPerFrame = 0;  // in a window: fixed steps per frame instead of the clock (a test aid)
    std::string windowScreenshot; // in a window: write the last frame as the window shows it
    std::string switchTier;       // in a window, test aid: "N:TIER"
    uint64_t toggleVsync = 0;     // in a window, test aid: the step at which vsync flips
    uint64_t cycleSettings = 0;   // in a window, test aid: every N steps, the next tier and post effects
    std::string settingsFile;     // default: the XDG config location
    std::optional<uint64_t> randomInput; // headless: the soak's seed (soak_play.hpp) instead of a replay
    uint64_t frames = 0;          // headless with --random-input: frames to play
    uint64_t warmupFrames = 0;    // with --random-input: the frames before growth is measured (0: a tenth)
    bool sound = true;
};

void addPlayOptions(CLI::App& app, PlayCommandOptions& options);
int runPlay(const PlayCommandOptions& options);

} // namespace sw::game
