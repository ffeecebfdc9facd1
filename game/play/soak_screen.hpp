#pragma once
// Where the soak shows its frames: off screen (headless), or in a window that the random
// player resizes and minimises. The soak's loop is the same for both (soak_play.hpp).
#include "context.hpp"
#include "headless.hpp"
#include "scene_renderer.hpp"
#include "window.hpp"
#include "window_presenter.hpp"

#include <memory>

namespace sw::game {

class SoakScreen {
public:
    virtual ~SoakScreen() = default;
    // One frame of `renderer`, fitted to the screen's size; nothing while minimised.
    virtual void show(render::SceneRenderer& renderer) = 0;
    virtual void waitIdle() = 0;
    // The window's inputs (a headless screen has none): a new size, minimised or not.
    virtual void resize(VkExtent2D) {}
    virtual void setMinimised(bool) {}
    virtual bool minimised() const { return false; }
    // Back at the first size and shown, for the samples.
    virtual void restoreFirstSize() {}
    virtual uint32_t swapchainRecreations() const { return 0; }
    virtual bool hasWindow() const { return false; }
    virtual uint32_t framesNotDrawn() const { return 0; } // asked for while minimised
};

class HeadlessSoakScreen final : public SoakScreen {
public:
    HeadlessSoakScreen(vk::Context& context, VkExtent2D extent, uint32_t framesInFlight);
    void show(render::SceneRenderer& renderer) override;
    void waitIdle() override { presenter_.waitIdle(); }

private:
    render::HeadlessPresenter presenter_;
};

class WindowSoakScreen final : public SoakScreen {
public:
    WindowSoakScreen(const render::WindowSystem& windows, vk::Context& context, VkExtent2D extent, uint32_t framesInFlight);
    void show(render::SceneRenderer& renderer) override;
    void waitIdle() override { presenter_.waitIdle(); }
    void resize(VkExtent2D size) override;
    // A minimised window is unmapped, as a window manager does to it; under Xvfb there is
    // none to iconify it, so the soak unmaps it itself (what the game sees is the same).
    void setMinimised(bool minimised) override;
    bool minimised() const override { return window_.minimised(); }
    void restoreFirstSize() override;
    uint32_t swapchainRecreations() const override { return presenter_.swapchainRecreations(); }
    bool hasWindow() const override { return true; }
    uint32_t framesNotDrawn() const override { return framesNotDrawn_; }

private:
    const render::WindowSystem& windows_;
    VkExtent2D firstSize_;
    render::Window window_;
    render::WindowPresenter presenter_;
    uint32_t framesNotDrawn_ = 0;
};

} // namespace sw::game
