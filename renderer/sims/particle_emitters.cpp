#include "particle_emitters.hpp"

#include <cmath>

namespace sw::sims {

gpu::ParticleEmitter basicEmitter(std::array<float, 3> origin, float speed, float lifetime, uint32_t seed) {
    gpu::ParticleEmitter e{};
    e.originX = origin[0];
    e.originY = origin[1];
    e.originZ = origin[2];
    e.coneCos = 1.0f;
    e.dirY = 1.0f;
    e.speedMin = e.speedMax = speed;
    e.lifetimeMin = e.lifetimeMax = lifetime;
    e.seed = seed;
    for (uint32_t k = 0; k < SW_PARTICLE_CURVE_KEYS; ++k) {
        e.size[k] = 0.1f;
        for (uint32_t c = 0; c < 4; ++c) e.colour[4 * k + c] = 1.0f;
    }
    return e;
}

uint32_t EmissionClock::take(double dt) {
    owed_ += perSecond_ * dt;
    const double whole = std::floor(owed_);
    owed_ -= whole;
    return static_cast<uint32_t>(whole);
}

} // namespace sw::sims
