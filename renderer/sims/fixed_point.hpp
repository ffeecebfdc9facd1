#pragma once
// Blood amounts in fixed point: 2^24 integer steps per unit, so sums are exact.
#include "sims/sims_shared.h"

#include <cmath>
#include <cstdint>

namespace sw::sims {

inline constexpr double kFixedOne = SW_BLOOD_FIXED_ONE;

// Units to steps, rounded; NaN and negatives become 0, and anything at or above the
// texel capacity is held just below it, so a deposit can never start a wrap-around.
inline uint32_t toFixed(double units) {
    if (!(units > 0.0)) return 0;
    const double steps = std::round(units * kFixedOne);
    const double highest = static_cast<double>(SW_BLOOD_TEXEL_CAPACITY) - 1.0;
    return static_cast<uint32_t>(steps < highest ? steps : highest);
}

inline double fromFixed(uint32_t steps) { return static_cast<double>(steps) / kFixedOne; }

// The stop threshold in steps; at least 1, so a dry texel (0) never counts as moving.
inline uint32_t thresholdSteps(double threshold) {
    const uint32_t steps = toFixed(threshold);
    return steps > 0 ? steps : 1u;
}

} // namespace sw::sims
