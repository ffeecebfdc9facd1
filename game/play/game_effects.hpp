#pragma once
// The game's particles on the GPU: a muzzle flash for every shot, sparks where a round
// hits the hull, and a blood spray where one hits a guard or the player, all from the
// effect files in assets/effects and colliding with the level's boxes. A wound or a death
// also throws a splatter at the hull behind it, whose drops land in the level's blood
// field (level_blood.hpp). When nothing is alive and nothing was asked for, the particle
// simulation records no work at all.
#include "frame_contributor.hpp"
#include "level_blood.hpp"
#include "particle_effect.hpp"
#include "particle_system.hpp"
#include "scene_renderer.hpp"
#include "sim/world.hpp"

namespace sw::game {

class GameEffects : public render::FrameContributor {
public:
    // `blood` (may be null, or have no field) outlives this object.
    GameEffects(vk::Context& context, render::ShaderLibrary& shaders, render::SceneRenderer& renderer, const World& world,
                LevelBlood* blood);
    ~GameEffects() override;
    GameEffects(const GameEffects&) = delete;
    GameEffects& operator=(const GameEffects&) = delete;

    // Once per simulation step: the step's events become emitters for the next frame.
    void observeStep(const World& world);
    // Once per frame, before it is recorded: how much time its particle step covers.
    void beginFrame(float seconds) { frameSeconds_ = seconds; }

    uint64_t emitted() const { return emitted_; }
    uint64_t framesSimulated() const { return framesSimulated_; }
    // The pool's slots in use now (a read-back: waits for the device) and its size.
    uint32_t particlesInUse();
    uint32_t particleCapacity() { return particles_.pool().capacity(); }
    // The particles' step and draw, and the blood field's pass, when there is work.
    void beforeScene(render::FrameState& frame) override;

private:
    void emit(const sims::ParticleEffect& effect, glm::vec2 position, glm::vec2 direction, float scale);
    void splatter(glm::vec2 position, glm::vec2 direction, float scale);

    render::SceneRenderer& renderer_;
    render::ParticleSystem particles_;
    sims::ParticleEffect muzzleFlash_, sparks_, bloodSpray_, bloodSplatter_;
    LevelBlood* blood_;
    std::vector<sims::gpu::ParticleEmitter> pending_;
    float frameSeconds_ = 0.0f;
    float quietSeconds_ = 1e9f; // since the last emission: past the longest lifetime, nothing is alive
    float longestLifetime_ = 0.0f;
    uint32_t seed_ = 1;
    uint64_t emitted_ = 0, framesSimulated_ = 0;
};

} // namespace sw::game
