#include "blood_params.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sw::sims {

const char* storageName(BloodStorage storage) {
    switch (storage) {
    case BloodStorage::Fixed32: return "fixed32";
    case BloodStorage::Fp32: return "fp32";
    case BloodStorage::Fp16: return "fp16";
    }
    return "unknown";
}

const char* roundingName(BloodRounding rounding) {
    return rounding == BloodRounding::Nearest ? "nearest" : "hashed";
}

double cflStep(double speed) { return kMaxCourantPerAxis / speed; }

SubstepPlan planSubsteps(double dt, double speed) {
    SubstepPlan plan;
    if (!std::isfinite(dt) || dt <= 0.0 || !std::isfinite(speed) || speed <= 0.0) return plan;
    const double exact = dt * speed / kMaxCourantPerAxis;
    // A tiny tolerance so that dt = k * dt_cfl gives k substeps, not k + 1 from rounding.
    const double count = std::ceil(exact * (1.0 - 1e-12));
    plan.count = static_cast<uint32_t>(std::clamp(count, 1.0, static_cast<double>(kMaxSubsteps)));
    if (count > kMaxSubsteps) dt = cflStep(speed) * kMaxSubsteps;
    plan.substep = dt / plan.count;
    plan.speedTimesDt = std::min(speed * plan.substep, kMaxCourantPerAxis);
    return plan;
}

uint32_t dryFraction32(double dryRate, double dt) {
    if (!(dryRate > 0.0) || !(dt > 0.0) || !std::isfinite(dryRate * dt)) return 0;
    const double fraction = -std::expm1(-dryRate * dt);
    return static_cast<uint32_t>(std::min(fraction * 4294967296.0, 4294967040.0));
}

void validate(const BloodParams& params) {
    if (!std::isfinite(params.speed) || params.speed <= 0.0)
        throw std::invalid_argument("blood speed must be positive and finite");
    if (!std::isfinite(params.threshold) || params.threshold < 0.0)
        throw std::invalid_argument("blood threshold must be zero or more and finite");
    if (!std::isfinite(params.dryRate) || params.dryRate < 0.0)
        throw std::invalid_argument("blood drying rate must be zero or more and finite");
}

} // namespace sw::sims
