#include "animation_layer.hpp"

#include <algorithm>
#include <cmath>

namespace sw::game {

void AnimationLayer::play(Clip clip, float fadeSeconds) {
    if (clip == current_.clip) return;
    // Mid-fade, the clip fading out is dropped: the blend continues from what is mostly visible.
    previous_ = currentWeight() >= 0.5f || !previous_ ? current_ : *previous_;
    current_ = {clip, 0.0f};
    fadeElapsed_ = 0.0f;
    fadeSeconds_ = std::max(fadeSeconds, 0.0f);
    if (fadeSeconds_ == 0.0f) previous_.reset();
}

void AnimationLayer::tick(ClipState& state, float seconds, const std::array<float, kClipCount>& durations) {
    const float duration = durations[static_cast<size_t>(state.clip)];
    state.time += seconds;
    if (duration <= 0.0f) {
        state.time = 0.0f;
    } else if (clipLoops(state.clip)) {
        state.time = std::fmod(state.time, duration);
    } else {
        state.time = std::min(state.time, duration);
    }
}

void AnimationLayer::advance(float seconds, const std::array<float, kClipCount>& durations) {
    seconds = std::max(seconds, 0.0f);
    tick(current_, seconds, durations);
    if (previous_) {
        tick(*previous_, seconds, durations);
        fadeElapsed_ += seconds;
        if (fadeElapsed_ >= fadeSeconds_) previous_.reset();
    }
}

float AnimationLayer::currentWeight() const {
    if (!previous_ || fadeSeconds_ <= 0.0f) return 1.0f;
    return std::clamp(fadeElapsed_ / fadeSeconds_, 0.0f, 1.0f);
}

bool AnimationLayer::finished(const std::array<float, kClipCount>& durations) const {
    return !clipLoops(current_.clip) && current_.time >= durations[static_cast<size_t>(current_.clip)];
}

} // namespace sw::game
