#include "random_player.hpp"

namespace sw::game {
namespace {

// Chances per step or per frame, and run lengths in steps: a player who never stops.
constexpr float kJumpPerStep = 0.03f;
constexpr float kCrouchPerStep = 0.01f;
constexpr float kBurstPerStep = 0.02f;
constexpr float kReloadPerStep = 0.004f;
constexpr float kWeaponSwitchPerStep = 0.003f; // each way
constexpr float kAimChangePerStep = 0.03f;
constexpr uint32_t kShortestRun = 10, kRunSpread = 80;
constexpr uint32_t kShortestBurst = 5, kBurstSpread = 40;
constexpr float kPausePerFrame = 1.0f / 400;
constexpr uint32_t kShortestPause = 10, kPauseSpread = 50; // frames
constexpr float kTierSwitchPerFrame = 1.0f / 300;
constexpr float kPostSwitchPerFrame = 1.0f / 300;
constexpr float kLightingSwitchPerFrame = 1.0f / 600;
// In a window only: a resize every five seconds or so at 30 Hz, a minimise every half minute.
constexpr float kResizePerFrame = 1.0f / 150;
constexpr float kMinimisePerFrame = 1.0f / 900;
constexpr uint32_t kShortestMinimise = 5, kMinimiseSpread = 40; // frames
constexpr uint32_t kSmallestSide = 96, kSideSpread = 544;        // pixels: 96 to 639

uint16_t bit(Button button) { return static_cast<uint16_t>(button); }

} // namespace

RandomPlayer::RandomPlayer(uint64_t seed, bool windowed) : rng_(seed, 0x50a4u), windowed_(windowed) {}

InputFrame RandomPlayer::nextStep() {
    if (runSteps_ == 0) {
        const uint32_t way = rng_.nextBelow(5); // right three times as often as left: the level runs that way
        moving_ = way < 3 ? bit(Button::Right) : way == 3 ? bit(Button::Left) : 0;
        runSteps_ = kShortestRun + rng_.nextBelow(kRunSpread);
    }
    --runSteps_;
    if (fireSteps_ == 0 && rng_.nextUnit() < kBurstPerStep) fireSteps_ = kShortestBurst + rng_.nextBelow(kBurstSpread);
    if (rng_.nextUnit() < kAimChangePerStep) aim_ = {rng_.nextSigned(), rng_.nextSigned()};

    InputFrame input;
    input.buttons = moving_;
    input.aim = aim_;
    if (fireSteps_ > 0) {
        --fireSteps_;
        input.press(Button::Fire);
    }
    if (rng_.nextUnit() < kJumpPerStep) input.press(Button::Jump);
    if (rng_.nextUnit() < kCrouchPerStep) input.press(Button::Crouch);
    if (rng_.nextUnit() < kReloadPerStep) input.press(Button::Reload);
    if (rng_.nextUnit() < kWeaponSwitchPerStep) input.press(Button::NextWeapon);
    if (rng_.nextUnit() < kWeaponSwitchPerStep) input.press(Button::PreviousWeapon);
    return input;
}

SoakAction RandomPlayer::nextFrame() {
    const float roll = rng_.nextUnit();
    float below = kPausePerFrame;
    if (roll < below) return SoakAction::Pause;
    if (roll < (below += kTierSwitchPerFrame)) return SoakAction::SwitchTier;
    if (roll < (below += kPostSwitchPerFrame)) return SoakAction::SwitchPost;
    if (roll < (below += kLightingSwitchPerFrame)) return SoakAction::SwitchLighting;
    if (!windowed_) return SoakAction::None; // the same roll: a headless soak plays as before
    if (roll < (below += kResizePerFrame)) return SoakAction::Resize;
    if (roll < (below += kMinimisePerFrame)) return SoakAction::Minimise;
    return SoakAction::None;
}

uint32_t RandomPlayer::pauseFrames() { return kShortestPause + rng_.nextBelow(kPauseSpread); }

uint32_t RandomPlayer::minimisedFrames() { return kShortestMinimise + rng_.nextBelow(kMinimiseSpread); }

VkExtent2D RandomPlayer::windowSize() {
    const uint32_t width = kSmallestSide + rng_.nextBelow(kSideSpread);
    return {width, kSmallestSide + rng_.nextBelow(kSideSpread)};
}

} // namespace sw::game
