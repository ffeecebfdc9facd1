#pragma once
// The analytic motion the particle shaders integrate, in double precision: the exact
// solution of x'' = a - c x' from (x0, v0) after time t. Tests and swbench measure the
// GPU's float path against it.
#include <array>
#include <cmath>

namespace sw::sims {

using Vec3d = std::array<double, 3>;

struct MotionState {
    Vec3d position{};
    Vec3d velocity{};
};

inline MotionState analyticMotion(const MotionState& start, const Vec3d& acceleration, double drag, double t) {
    // f1 = (1 - e^{-ct}) / c, f2 = (t - f1) / c; their limits t and t^2/2 at c = 0.
    const double f1 = drag == 0.0 ? t : -std::expm1(-drag * t) / drag;
    const double f2 = drag == 0.0 ? 0.5 * t * t : (t - f1) / drag;
    const double decay = std::exp(-drag * t);
    MotionState end;
    for (int k = 0; k < 3; ++k) {
        end.position[k] = start.position[k] + start.velocity[k] * f1 + acceleration[k] * f2;
        end.velocity[k] = start.velocity[k] * decay + acceleration[k] * f1;
    }
    return end;
}

} // namespace sw::sims
