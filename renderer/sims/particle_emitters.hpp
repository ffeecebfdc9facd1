#pragma once
// Building emitter-table entries on the host: a plain entry with sensible defaults, and
// the fixed-rate request counter that turns "particles per second" into whole particles per step.
#include "sims/particle_shared.h"

#include <array>
#include <cstdint>

namespace sw::sims {

// A point emitter firing straight up at `speed` m/s, no cone, no drag, no gravity,
// white and 0.1 m: callers set what they test or show.
gpu::ParticleEmitter basicEmitter(std::array<float, 3> origin, float speed, float lifetime, uint32_t seed);

// Carries the fraction of a particle between steps, so a rate is met on average at any
// frame rate (20 per second at 144 Hz is not zero per step).
class EmissionClock {
public:
    explicit EmissionClock(double perSecond = 0.0) : perSecond_(perSecond) {}
    uint32_t take(double dt);

private:
    double perSecond_;
    double owed_ = 0.0;
};

} // namespace sw::sims
