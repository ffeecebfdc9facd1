#pragma once
// Two layers over one skeleton: locomotion (idle, run, jump, crouch) drives the whole
// body; an action (fire, reload) plays over the upper body with a weight that fades in
// when it starts and out when it ends. Every change of clip cross-fades.
#include "animation_layer.hpp"

#include <glm/mat4x4.hpp>

namespace sw::game {

// Seconds: short enough to stay responsive, long enough to hide the pop.
struct AnimationTiming {
    float locomotionFade = 0.15f;
    float jumpFade = 0.08f;   // leaving the ground reads at once
    float actionFadeIn = 0.06f;
    float actionFadeOut = 0.2f;
};

struct AnimationIntent {
    Clip locomotion = Clip::Idle;
    std::optional<Clip> action;  // Fire or Reload while it is wanted
    bool actionStarted = false;  // a new shot or reload this update: the clip restarts
};

class CharacterAnimator {
public:
    explicit CharacterAnimator(const CharacterRig& rig, AnimationTiming timing = {});

    void update(const AnimationIntent& intent, float seconds);

    // Every node's local transform (the rig scene's nodes).
    std::vector<scene::Transform> pose() const;

    const AnimationLayer& lower() const { return lower_; }
    const AnimationLayer& upper() const { return upper_; }
    float upperWeight() const { return upperWeight_; } // the action's share of the upper body

private:
    void sampleLayer(const AnimationLayer& layer, std::vector<scene::Transform>& pose) const;

    const CharacterRig& rig_;
    AnimationTiming timing_;
    std::array<float, kClipCount> durations_{};
    AnimationLayer lower_;
    AnimationLayer upper_;
    float upperWeight_ = 0.0f;
    bool actionActive_ = false;
};

scene::Transform blendTransforms(const scene::Transform& a, const scene::Transform& b, float t);

// The skin's joint matrices for a pose with the whole character placed by `root`.
std::vector<glm::mat4> skinMatrices(const CharacterRig& rig, const std::vector<scene::Transform>& pose, const glm::mat4& root);

} // namespace sw::game
