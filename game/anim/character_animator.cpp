#include "character_animator.hpp"

#include "animation_sampling.hpp"

#include <algorithm>

namespace sw::game {

scene::Transform blendTransforms(const scene::Transform& a, const scene::Transform& b, float t) {
    scene::Transform out;
    out.translation = glm::mix(a.translation, b.translation, t);
    out.scale = glm::mix(a.scale, b.scale, t);
    out.rotation = glm::slerp(a.rotation, b.rotation, t); // the shorter way round
    return out;
}

CharacterAnimator::CharacterAnimator(const CharacterRig& rig, AnimationTiming timing)
    : rig_(rig), timing_(timing), upper_(Clip::Fire) {
    for (int c = 0; c < kClipCount; ++c) durations_[static_cast<size_t>(c)] = rig.animation(static_cast<Clip>(c)).duration;
}

void CharacterAnimator::update(const AnimationIntent& intent, float seconds) {
    lower_.play(intent.locomotion, intent.locomotion == Clip::Jump ? timing_.jumpFade : timing_.locomotionFade);
    if (intent.action && (intent.actionStarted || !actionActive_ || upper_.current().clip != *intent.action)) {
        if (upper_.current().clip == *intent.action) upper_ = AnimationLayer(*intent.action); // restart: a new shot
        else upper_.play(*intent.action, actionActive_ ? timing_.actionFadeIn : 0.0f);
        actionActive_ = true;
    }
    const float actionLeft = durations_[static_cast<size_t>(upper_.current().clip)] - upper_.current().time;
    lower_.advance(seconds, durations_);
    upper_.advance(seconds, durations_);
    // An action ends when its clip has played out and nothing asks for it any more; the
    // fade out starts at that moment, not at the start of this update.
    float fadeSeconds = seconds;
    if (actionActive_ && !intent.action && upper_.finished(durations_)) {
        actionActive_ = false;
        fadeSeconds = std::max(0.0f, seconds - std::max(actionLeft, 0.0f));
    }
    if (actionActive_) upperWeight_ = std::min(1.0f, upperWeight_ + fadeSeconds / timing_.actionFadeIn);
    else upperWeight_ = std::max(0.0f, upperWeight_ - fadeSeconds / timing_.actionFadeOut);
}

void CharacterAnimator::sampleLayer(const AnimationLayer& layer, std::vector<scene::Transform>& pose) const {
    std::vector<scene::Transform> now = pose;
    scene::applyAnimation(rig_.animation(layer.current().clip), layer.current().time, now);
    if (!layer.previous()) {
        pose = std::move(now);
        return;
    }
    std::vector<scene::Transform> before = pose;
    scene::applyAnimation(rig_.animation(layer.previous()->clip), layer.previous()->time, before);
    const float weight = layer.currentWeight();
    for (size_t n = 0; n < pose.size(); ++n) pose[n] = blendTransforms(before[n], now[n], weight);
}

std::vector<scene::Transform> CharacterAnimator::pose() const {
    std::vector<scene::Transform> lowerPose = scene::restPose(rig_.scene());
    sampleLayer(lower_, lowerPose);
    if (upperWeight_ <= 0.0f) return lowerPose;
    // The action plays over the locomotion pose: joints it does not animate keep that pose.
    std::vector<scene::Transform> actionPose = lowerPose;
    sampleLayer(upper_, actionPose);
    for (size_t n = 0; n < lowerPose.size(); ++n)
        if (rig_.upperBody(static_cast<int>(n))) lowerPose[n] = blendTransforms(lowerPose[n], actionPose[n], upperWeight_);
    return lowerPose;
}

std::vector<glm::mat4> skinMatrices(const CharacterRig& rig, const std::vector<scene::Transform>& pose, const glm::mat4& root) {
    std::vector<glm::mat4> worlds = scene::nodeWorlds(rig.scene(), pose);
    for (glm::mat4& world : worlds) world = root * world;
    return scene::jointMatrices(rig.skin(), worlds);
}

} // namespace sw::game
