#pragma once
// One layer of clip playback with cross-fades: the clip now playing and the one it
// fades from, each with its own clock. The weights are what the pose blends by.
#include "character_rig.hpp"

#include <optional>

namespace sw::game {

struct ClipState {
    Clip clip = Clip::Idle;
    float time = 0.0f; // seconds into the clip, wrapped (loops) or held at the end
};

class AnimationLayer {
public:
    explicit AnimationLayer(Clip initial = Clip::Idle) : current_{initial, 0.0f} {}

    // Starts `clip` from its beginning, fading from what plays now over `fadeSeconds`.
    // Asking for the clip already playing changes nothing (it keeps its phase).
    void play(Clip clip, float fadeSeconds);
    // Advances both clocks; `durations` gives each clip's length in seconds.
    void advance(float seconds, const std::array<float, kClipCount>& durations);

    const ClipState& current() const { return current_; }
    const std::optional<ClipState>& previous() const { return previous_; }
    // The current clip's share of the blend, 0 to 1; the previous clip has the rest.
    float currentWeight() const;
    // A one-shot clip that has reached its last key.
    bool finished(const std::array<float, kClipCount>& durations) const;

private:
    static void tick(ClipState& state, float seconds, const std::array<float, kClipCount>& durations);
    ClipState current_;
    std::optional<ClipState> previous_;
    float fadeElapsed_ = 0.0f, fadeSeconds_ = 0.0f;
};

} // namespace sw::game
