#pragma once
// The windowed loop: render into the offscreen target, blit to the swapchain image,
// present; recreate on resize, SUBOPTIMAL or OUT_OF_DATE; sleep while minimised.
#include "image_file.hpp"
#include "scene_renderer.hpp"
#include "window.hpp"

#include <functional>

namespace sw::render {

enum class FrameRequest {
    Render,
    RenderAndCapture, // render, present, and hand the presented image to onCapture
    Stop,
};

struct WindowedOptions {
    uint32_t frames = 0;       // 0: until the window is closed
    bool vsync = true;
    uint32_t resizeCycles = 0; // test aid: resize the window this many times while rendering
    // Called before each frame is recorded with the seconds since the previous one; the
    // application updates the scene here and says what to do with the frame.
    std::function<FrameRequest(double)> beforeFrame;
    // Receives the swapchain image of a RenderAndCapture frame as the window shows it (RGBA).
    std::function<void(const Rgba8Image&)> onCapture;
};

struct WindowedResult {
    uint32_t framesPresented = 0;
    uint32_t swapchainRecreations = 0;
};

WindowedResult runWindowLoop(const WindowSystem& windows, Window& window, vk::Context& context, SceneRenderer& renderer,
                             const WindowedOptions& options);

} // namespace sw::render
