#include "game_session.hpp"

#include "freed_memory.hpp"

#include <stdexcept>

namespace sw::game {

// What draws the game at one configuration; the layers that contribute to the renderer
// are made after it and go before it.
struct GameSession::Presentation {
    std::unique_ptr<render::SceneRenderer> renderer;
    std::unique_ptr<HudLayer> hud;
    std::unique_ptr<GameEffects> effects;
    ~Presentation() {
        effects.reset();
        hud.reset();
    }
};

GameSession::GameSession(vk::Context& context, render::ShaderLibrary& shaders, const std::string& levelId, uint64_t seed)
    : GameSession(context, shaders, loadGameAssets(levelId), seed) {}

GameSession::GameSession(vk::Context& context, render::ShaderLibrary& shaders, std::shared_ptr<const GameAssets> assets,
                         uint64_t seed)
    : context_(context), shaders_(shaders), assets_(std::move(assets)), world_(assets_->playable.level, assets_->weapons, seed),
      level_(buildLevelScene(world_, assets_->playable, assets_->rigs)), view_(level_.scene),
      characters_(assets_->rigs, level_.player, level_.enemies), blood_(context, level_.scene) {}

GameSession::~GameSession() = default;

void GameSession::applySettings(const render::RenderSettings& settings) {
    if (presentation_) {
        presentation_.reset();
        returnFreedMemory(); // the old renderer's, before the new one is built
    }
    settings_ = settings;
    auto presentation = std::make_unique<Presentation>();
    presentation->renderer = std::make_unique<render::SceneRenderer>(context_, shaders_, view_, settings);
    presentation->hud = std::make_unique<HudLayer>(context_, shaders_, *presentation->renderer);
    presentation->effects = std::make_unique<GameEffects>(context_, shaders_, *presentation->renderer, world_, &blood_);
    presentation_ = std::move(presentation);
}

render::SceneRenderer& GameSession::renderer() {
    if (!presentation_) throw std::logic_error("GameSession: applySettings() makes the renderer before the first frame");
    return *presentation_->renderer;
}

const GameEffects& GameSession::effects() const {
    if (!presentation_) throw std::logic_error("GameSession: no presentation yet");
    return *presentation_->effects;
}

GameEffects& GameSession::effects() {
    if (!presentation_) throw std::logic_error("GameSession: no presentation yet");
    return *presentation_->effects;
}

void GameSession::step(const InputFrame& input) {
    renderer(); // a presentation exists: its layers observe the step
    world_.step(input);
    presentation_->hud->observeStep(world_);
    characters_.observeStep(world_);
    presentation_->effects->observeStep(world_);
}

void GameSession::prepareFrame(float alpha, float seconds, const PauseMenu* menu) {
    updateLevelScene(view_, level_, world_, alpha);
    // Animation runs on simulation time: paused, it stops; a replay looks the same at any frame rate.
    characters_.present(view_, world_, alpha, seconds);
    presentation_->effects->beginFrame(seconds);
    presentation_->hud->compose(world_, menu);
}

} // namespace sw::game
