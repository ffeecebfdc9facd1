#include "sim/fixed_step.hpp"

#include <cmath>

namespace sw::game {

int secondsToSteps(float seconds) {
    return static_cast<int>(std::lround(static_cast<double>(seconds) * kStepsPerSecond));
}

StepPlan FixedStepClock::advance(double frameSeconds) {
    constexpr double step = 1.0 / kStepsPerSecond;
    if (frameSeconds > 0.0) accumulated_ += frameSeconds;
    StepPlan plan;
    while (accumulated_ >= step && plan.steps < maxStepsPerFrame_) {
        accumulated_ -= step;
        ++plan.steps;
    }
    if (accumulated_ >= step) accumulated_ = std::fmod(accumulated_, step); // dropped time
    plan.alpha = static_cast<float>(accumulated_ / step);
    if (plan.alpha >= 1.0f) plan.alpha = 0.0f; // float rounding at the edge
    return plan;
}

} // namespace sw::game
