#pragma once
// The viewer's windowed loop: present the renderer's frames until the window closes (or
// `frames` are shown), following resizes; the game runs its own loop (game/play).
#include "window_presenter.hpp"

namespace sw::render {

struct WindowedOptions {
    uint32_t frames = 0;       // 0: until the window is closed
    bool vsync = true;
    uint32_t resizeCycles = 0; // test aid: resize the window this many times while rendering
    uint32_t framesInFlight = 2;
};

struct WindowedResult {
    uint32_t framesPresented = 0;
    uint32_t swapchainRecreations = 0;
};

WindowedResult runWindowLoop(const WindowSystem& windows, Window& window, vk::Context& context, SceneRenderer& renderer,
                             const WindowedOptions& options);

} // namespace sw::render
