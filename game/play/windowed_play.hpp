#pragma once
// The game in a window: keyboard, mouse and gamepad sampled once per 60 Hz step,
// rendering decoupled and interpolated, the HUD over it, a pause menu whose changes are
// saved to the settings file; the inputs can be recorded.
#include "headless_play.hpp"
#include "settings/settings.hpp"
#include "window.hpp"
#include "../cli/tier_selection.hpp"

namespace sw::game {

struct WindowedPlayOptions {
    uint32_t width = 1280, height = 720;
    bool vsync = true;
    std::string record; // replay file to write, or empty
    TierOptions tiers;
    uint64_t maxSteps = 0; // 0: until the window closes or the level is complete
    // Test aids: a fixed number of steps per frame instead of the wall clock (0: real
    // time), and a screenshot of the window's last frame.
    uint32_t stepsPerFrame = 0;
    std::filesystem::path screenshot;
    // Test aid: at this step, choose `switchTierTo` as the pause menu's tier item would
    // (0: never), so the live tier switch runs without key presses.
    uint64_t switchTierAtStep = 0;
    std::string switchTierTo;
    uint64_t toggleVsyncAtStep = 0; // the same for the menu's vsync item (0: never)
    bool sound = true; // false: no OpenAL at all (--no-sound)
    std::vector<render::PostEffectChoice> post; // --edges, --glow, ...
    Settings settings;
    std::filesystem::path settingsFile; // where the pause menu saves
};

PlayResult playWindowed(const render::WindowSystem& windows, vk::Context& context, render::ShaderLibrary& shaders,
                        const WindowedPlayOptions& options);

} // namespace sw::game
