#pragma once
// A particle effect as data: one JSON file per effect under assets/effects/ (the format
// is in docs/sims.md, "Effect files"). Parsing names the file and the field at fault.
#include "sims/particle_shared.h"

#include <array>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace sw::sims {

enum class ParticleBlend { Additive, Alpha };

struct ParticleEffect {
    std::string name;
    ParticleBlend blend = ParticleBlend::Additive;
    double rate = 0.0;        // particles per second while the emitter lives
    uint32_t burst = 0;       // particles on the emitter's first step
    std::array<float, 2> lifetime{1.0f, 1.0f}; // seconds, min and max
    std::array<float, 2> speed{1.0f, 1.0f};    // m/s, min and max
    float coneDegrees = 0.0f; // half angle around the direction
    std::array<float, 3> direction{0.0f, 1.0f, 0.0f};
    std::array<float, 3> gravity{0.0f, -9.81f, 0.0f}; // m/s^2: any constant acceleration (smoke rises)
    float drag = 0.0f;        // 1/s
    bool collide = false;
    float restitution = 0.0f;
    float depositBlood = 0.0f; // > 0: blood spray, each particle deposits this much where it lands
    std::array<float, SW_PARTICLE_CURVE_KEYS> sizeOverLife{};                   // metres
    std::array<std::array<float, 4>, SW_PARTICLE_CURVE_KEYS> colourOverLife{}; // linear rgba
};

// "assets/effects/fire.json: field 'drag': must be a number >= 0, got -1".
class EffectError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// `source` names the text in errors (usually its path).
ParticleEffect parseParticleEffect(const std::string& text, const std::string& source);
ParticleEffect loadParticleEffect(const std::filesystem::path& path);

// The emitter-table entry for this effect at `origin`; `requested` is left 0.
gpu::ParticleEmitter emitterFor(const ParticleEffect& effect, std::array<float, 3> origin, uint32_t seed);

} // namespace sw::sims
