#include "game_effects.hpp"

#include "shader_library.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cstring>

namespace sw::game {
namespace {

constexpr uint32_t kParticleCapacity = 1u << 15;
constexpr float kBoxDepth = 2.0f; // the level's boxes reach this far either side of the play plane
// The effect files are sized for a close look (view --effect); the game's camera stands
// about 16 m back, where a 2 cm droplet would be half a pixel.
constexpr float kGameSizeScale = 3.0f;

sims::ParticleEffect loadEffect(const char* name) {
    return sims::loadParticleEffect(render::sourceRoot() / "assets" / "effects" / (std::string(name) + ".json"));
}

std::vector<sims::gpu::ParticleBox> levelBoxes(const Level& level) {
    std::vector<sims::gpu::ParticleBox> boxes;
    for (const Solid& solid : level.solids) {
        if (boxes.size() == sims::ParticleLimits::maxBoxes) break;
        sims::gpu::ParticleBox box{};
        box.minX = solid.box.min.x;
        box.minY = solid.box.min.y;
        box.minZ = -kBoxDepth;
        box.maxX = solid.box.max.x;
        box.maxY = solid.box.max.y;
        box.maxZ = kBoxDepth;
        box.surface = -1;
        boxes.push_back(box);
    }
    return boxes;
}

} // namespace

GameEffects::GameEffects(vk::Context& context, render::ShaderLibrary& shaders, render::SceneRenderer& renderer,
                         const World& world, LevelBlood* blood)
    : renderer_(renderer),
      particles_(context, shaders, renderer.tier(), renderer.formats(), kParticleCapacity, renderer.framesInFlight()),
      muzzleFlash_(loadEffect("muzzle_flash")), sparks_(loadEffect("sparks")), bloodSpray_(loadEffect("blood_spray")),
      bloodSplatter_(loadEffect("blood_splatter")), blood_(blood && blood->hasField() ? blood : nullptr) {
    auto boxes = levelBoxes(world.level());
    if (blood_) {
        blood_->setFramesInFlight(renderer.framesInFlight());
        for (const auto& box : blood_->receiverBoxes())
            if (boxes.size() < sims::ParticleLimits::maxBoxes) boxes.push_back(box);
    }
    particles_.pool().setBoxes(boxes);
    for (const auto* effect : {&muzzleFlash_, &sparks_, &bloodSpray_, &bloodSplatter_})
        longestLifetime_ = std::max(longestLifetime_, effect->lifetime[1]);
    renderer.addContributor(this);
}

GameEffects::~GameEffects() { renderer_.removeContributor(this); }

void GameEffects::beforeScene(render::FrameState& frame) {
    // Idle when idle: no emitters and every particle past its lifetime means no dispatch,
    // and no billboards to draw (ps3.0 would pay a pass reading depth for them).
    const bool stepParticles = !pending_.empty() || quietSeconds_ <= longestLifetime_;
    const float seconds = std::max(frameSeconds_, 1e-4f);
    if (stepParticles) {
        quietSeconds_ = pending_.empty() ? quietSeconds_ + frameSeconds_ : 0.0f;
        particles_.declare(frame, std::move(pending_), seconds);
        pending_.clear();
        ++framesSimulated_;
    }
    if (blood_) blood_->declare(frame, stepParticles ? &particles_ : nullptr, seconds);
}

void GameEffects::emit(const sims::ParticleEffect& effect, glm::vec2 position, glm::vec2 direction, float scale) {
    if (pending_.size() >= sims::ParticleLimits::maxEmitters) return; // a frame this busy will not miss one more
    sims::gpu::ParticleEmitter emitter = sims::emitterFor(effect, {position.x, position.y, 0.0f}, ++seed_);
    const float length = glm::length(direction);
    const glm::vec2 d = length > 1e-6f ? direction / length : glm::vec2(0.0f, 1.0f);
    emitter.dirX = d.x;
    emitter.dirY = d.y;
    emitter.dirZ = 0.15f; // a little toward the camera, so a spray reads as a spray
    for (float& size : emitter.size) size *= kGameSizeScale;
    emitter.requested = std::max(1u, static_cast<uint32_t>(static_cast<float>(effect.burst) * scale));
    emitted_ += emitter.requested;
    pending_.push_back(emitter);
}

// Blood thrown back at the hull behind the wound: its drops land in the level's blood field.
void GameEffects::splatter(glm::vec2 position, glm::vec2 direction, float scale) {
    if (!blood_ || pending_.size() >= sims::ParticleLimits::maxEmitters) return;
    sims::gpu::ParticleEmitter emitter = sims::emitterFor(bloodSplatter_, {position.x, position.y, 0.0f}, ++seed_);
    const float length = glm::length(direction);
    const glm::vec2 d = length > 1e-6f ? direction / length : glm::vec2(0.0f);
    // Mostly back, carried on a little along the shot.
    const glm::vec3 back = glm::normalize(glm::vec3(d.x * 0.35f, 0.25f, -1.0f));
    emitter.dirX = back.x;
    emitter.dirY = back.y;
    emitter.dirZ = back.z;
    for (float& size : emitter.size) size *= kGameSizeScale;
    emitter.requested = std::max(1u, static_cast<uint32_t>(static_cast<float>(bloodSplatter_.burst) * scale));
    emitted_ += emitter.requested;
    pending_.push_back(emitter);
    blood_->noteSplatter({position.x, position.y, 0.0f});
}

void GameEffects::observeStep(const World& world) {
    for (const GameEvent& event : world.events()) {
        switch (event.kind) {
        case EventKind::Shot: emit(muzzleFlash_, event.position, event.direction, 1.0f); break;
        case EventKind::Impact: emit(sparks_, event.position, -event.direction, 0.5f); break;
        case EventKind::BloodSpray: {
            const float scale = std::clamp(event.amount, 0.25f, 3.0f) * 0.5f;
            emit(bloodSpray_, event.position, event.direction, scale);
            splatter(event.position, event.direction, scale);
            break;
        }
        default: break;
        }
    }
}

uint32_t GameEffects::particlesInUse() {
    auto& pool = particles_.pool();
    return pool.capacity() - std::min(pool.counters().dead, pool.capacity());
}

} // namespace sw::game
