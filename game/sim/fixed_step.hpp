#pragma once
// The simulation runs at a fixed 60 Hz whatever the frame rate: the renderer asks the
// clock, once per rendered frame, how many steps to run and how far between the last two
// states to draw. Only the inputs of each step reach the simulation, so the frame rate
// cannot change a replay's outcome.
namespace sw::game {

inline constexpr int kStepsPerSecond = 60;
inline constexpr float kStepSeconds = 1.0f / static_cast<float>(kStepsPerSecond);

// Whole steps for a duration, rounded to nearest (tunables are written in seconds).
int secondsToSteps(float seconds);

struct StepPlan {
    int steps = 0;       // simulation steps to run this frame
    float alpha = 0.0f;  // render at lerp(previous, current, alpha), in [0, 1)
};

class FixedStepClock {
public:
    // After a long stall (a debugger, a window drag) the clock runs at most this many
    // steps in one frame and drops the rest, rather than falling further behind.
    explicit FixedStepClock(int maxStepsPerFrame = 8) : maxStepsPerFrame_(maxStepsPerFrame) {}

    // frameSeconds: real time since the previous frame; negative values count as 0.
    StepPlan advance(double frameSeconds);
    // Where between the last two states the clock stands now (advance's last alpha).
    float alpha() const { return static_cast<float>(accumulated_ * kStepsPerSecond); }

private:
    double accumulated_ = 0.0; // double: hours of frames do not drift
    int maxStepsPerFrame_;
};

} // namespace sw::game
