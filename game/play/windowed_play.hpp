#pragma once
// The game in a window: keyboard and mouse (gamepads through GLFW) sampled once per
// 60 Hz step, rendering decoupled and interpolated; the inputs can be recorded.
#include "headless_play.hpp"
#include "window.hpp"
#include "../cli/tier_selection.hpp"

namespace sw::game {

struct WindowedPlayOptions {
    uint32_t width = 1280, height = 720;
    bool vsync = true;
    std::string record; // replay file to write, or empty
    TierOptions tiers;
    uint64_t maxSteps = 0; // 0: until the window closes or the level is complete
};

PlayResult playWindowed(const render::WindowSystem& windows, vk::Context& context, render::ShaderLibrary& shaders,
                        const WindowedPlayOptions& options);

} // namespace sw::game
