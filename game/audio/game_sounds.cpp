#include "game_sounds.hpp"

#include <algorithm>
#include <cmath>

namespace sw::game {
namespace {

constexpr float kPanWidth = 12.0f;       // metres either side of the player that span the stereo field
constexpr float kHearingRange = 30.0f;   // metres at which a guard's shot has faded to nothing
constexpr int kFootstepSteps = 18;       // a stride at running speed, in 60 Hz steps
constexpr float kRunningSpeed = 0.5f;
constexpr int kMaxImpactsPerStep = 2;    // a shotgun's eight pellets still make one clatter

float distanceGain(float dx) { return std::clamp(1.0f - std::abs(dx) / kHearingRange, 0.0f, 1.0f); }

} // namespace

Sound shotSound(WeaponId weapon) {
    switch (weapon) {
    case WeaponId::Pistol: return Sound::PistolShot;
    case WeaponId::Shotgun: return Sound::ShotgunShot;
    case WeaponId::Smg: return Sound::SmgShot;
    case WeaponId::Rifle: return Sound::RifleShot;
    }
    return Sound::PistolShot;
}

std::vector<SoundCue> GameSounds::cues(const World& world) {
    std::vector<SoundCue> cues;
    const float listener = world.player().feet.x;
    auto at = [&](Sound sound, float x, float gain) {
        const float dx = x - listener;
        const float g = gain * distanceGain(dx);
        if (g > 0.0f) cues.push_back({sound, std::clamp(dx / kPanWidth, -1.0f, 1.0f), g});
    };
    int impacts = 0;
    for (const GameEvent& event : world.events()) {
        const bool byPlayer = event.subject < 0;
        switch (event.kind) {
        case EventKind::Shot: {
            const WeaponId weapon = byPlayer || static_cast<size_t>(event.subject) >= world.enemies().size()
                                        ? world.player().arsenal.current
                                        : world.enemies()[static_cast<size_t>(event.subject)].arsenal.current;
            at(shotSound(weapon), event.position.x, byPlayer ? 1.0f : 0.8f);
            break;
        }
        case EventKind::ReloadStarted: at(Sound::Reload, byPlayer ? listener : event.position.x, byPlayer ? 0.8f : 0.5f); break;
        case EventKind::Impact:
            if (impacts++ < kMaxImpactsPerStep) at(Sound::Impact, event.position.x, 0.35f);
            break;
        case EventKind::PlayerHurt: at(Sound::Hurt, listener, 0.9f); break;
        case EventKind::EnemyKilled: at(Sound::GuardDown, event.position.x, 0.9f); break;
        case EventKind::PickupTaken: at(Sound::Pickup, listener, 0.7f); break;
        default: break;
        }
    }
    const Player& player = world.player();
    const bool running = player.alive() && player.grounded && std::abs(player.velocity.x) > kRunningSpeed;
    if (!running) {
        stepsToNextFootstep_ = 0; // the first stride after a stop is heard at once
    } else if (stepsToNextFootstep_-- <= 0) {
        at(Sound::Footstep, listener, 0.45f);
        stepsToNextFootstep_ = kFootstepSteps - 1;
    }
    return cues;
}

} // namespace sw::game
