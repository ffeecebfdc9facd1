#pragma once
// The HUD and the pause menu drawn over the game: builds the frame's overlay from the
// world, and draws it over the finished frame (the overlay pass, after the post effects).
#include "ui/hud.hpp"
#include "ui/pause_menu.hpp"

#include "frame_contributor.hpp"
#include "overlay_pass.hpp"
#include "scene_renderer.hpp"

namespace sw::game {

class HudLayer : public render::FrameContributor {
public:
    HudLayer(vk::Context& context, render::ShaderLibrary& shaders, render::SceneRenderer& renderer);
    ~HudLayer() override { renderer_.removeContributor(this); }
    HudLayer(const HudLayer&) = delete;
    HudLayer& operator=(const HudLayer&) = delete;

    void observeStep(const World& world) { hud_.observe(world); }
    // Builds the overlay the next frame draws: the HUD, and the menu over it when given.
    void compose(const World& world, const PauseMenu* menu);
    void afterPost(render::FrameState& frame) override { pass_.declare(frame, list_); }

private:
    render::OverlayPass pass_;
    Hud hud_;
    render::OverlayList list_;
    render::SceneRenderer& renderer_;
};

} // namespace sw::game
