#include "soak_screen.hpp"

#include <chrono>
#include <thread>

namespace sw::game {

HeadlessSoakScreen::HeadlessSoakScreen(vk::Context& context, VkExtent2D extent, uint32_t framesInFlight)
    : presenter_(context, extent, framesInFlight) {}

void HeadlessSoakScreen::show(render::SceneRenderer& renderer) { presenter_.frame(renderer, false); }

WindowSoakScreen::WindowSoakScreen(const render::WindowSystem& windows, vk::Context& context, VkExtent2D extent,
                                   uint32_t framesInFlight)
    : windows_(windows), firstSize_(extent), window_(context.instance().get(), extent.width, extent.height, "Sweet Water soak"),
      presenter_(context, window_, false, framesInFlight) {}

void WindowSoakScreen::show(render::SceneRenderer& renderer) {
    windows_.poll();
    if (!presenter_.ready()) { // minimised: the frame is not drawn, as in the game
        ++framesNotDrawn_;
        return;
    }
    renderer.resize(presenter_.extent().width, presenter_.extent().height);
    presenter_.present(renderer);
}

void WindowSoakScreen::resize(VkExtent2D size) { window_.requestSize(size.width, size.height); }

void WindowSoakScreen::setMinimised(bool minimised) {
    if (minimised) window_.hide();
    else window_.show();
}

void WindowSoakScreen::restoreFirstSize() {
    setMinimised(false);
    resize(firstSize_);
    // The server answers in its own time: wait (at most two seconds) for the new size.
    for (int i = 0; i < 200; ++i) {
        windows_.poll();
        const VkExtent2D size = window_.framebufferSize();
        if (size.width == firstSize_.width && size.height == firstSize_.height && !window_.minimised()) return;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
}

} // namespace sw::game
