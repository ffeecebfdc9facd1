#pragma once
// One game being played, headless or in a window: the world and its level, the level as a
// scene and the render world the renderers draw, the characters' animation and the blood
// field; and its presentation at the current render settings (a renderer, its HUD, the
// particles), rebuilt on a tier or post-effect switch while the game goes on. The loop
// that drives it (a replay, or a window's input and clock) and the presenter are the caller's.
#include "character_presenter.hpp"
#include "game_assets.hpp"
#include "game_effects.hpp"
#include "hud_layer.hpp"
#include "level_blood.hpp"
#include "level_scene.hpp"

#include "render_settings.hpp"
#include "render_world.hpp"
#include "sim/input.hpp"

#include <memory>
#include <string>

namespace sw::game {

class GameSession {
public:
    // The game without a presentation: applySettings() makes one before the first frame
    // (the tier may be chosen by measuring the level first: view()).
    GameSession(vk::Context& context, render::ShaderLibrary& shaders, const std::string& levelId, uint64_t seed);
    // A session on assets loaded before (a restart of the level loads nothing again).
    GameSession(vk::Context& context, render::ShaderLibrary& shaders, std::shared_ptr<const GameAssets> assets, uint64_t seed);
    ~GameSession();
    GameSession(const GameSession&) = delete;
    GameSession& operator=(const GameSession&) = delete;

    const World& world() const { return world_; }
    const render::RenderWorld& view() const { return view_; }
    const scene::Scene& scene() const { return level_.scene; }
    const LevelScene& level() const { return level_; }
    // What the auto tier's cache knows the level by: its id and its file's fingerprint.
    const std::string& sceneKey() const { return assets_->sceneKey; }
    const std::shared_ptr<const GameAssets>& assets() const { return assets_; }
    // One 60 Hz step: the world, then what follows its events (HUD, animation, particles).
    void step(const InputFrame& input);
    // Before a frame: what moves placed `alpha` of the way through the last step, `seconds`
    // of animation and particle time, the HUD (and the menu over it when given).
    void prepareFrame(float alpha, float seconds, const PauseMenu* menu);

    render::SceneRenderer& renderer();
    const render::RenderSettings& settings() const { return settings_; }
    // A new presentation: the renderer, the HUD and the particles made anew for `settings`
    // (its tier already chosen); the world, the animation and the blood field stay.
    void applySettings(const render::RenderSettings& settings);

    const GameEffects& effects() const;
    GameEffects& effects();
    LevelBlood& blood() { return blood_; }

private:
    struct Presentation;
    vk::Context& context_;
    render::ShaderLibrary& shaders_;
    std::shared_ptr<const GameAssets> assets_;
    World world_;
    LevelScene level_;
    render::RenderWorld view_;
    CharacterPresenter characters_;
    LevelBlood blood_; // outlives the presentations: a tier switch keeps the blood
    render::RenderSettings settings_;
    std::unique_ptr<Presentation> presentation_;
};

} // namespace sw::game
