#pragma once
// The game's sounds, synthesised at start-up rather than shipped as files: shots per
// weapon, reloads, footsteps, impacts, hurt and death cues, and a music loop. Each is
// deterministic (a fixed seed per sound), mono 16-bit PCM at kSampleRate.
#include <cstdint>
#include <string_view>
#include <vector>

namespace sw::game {

inline constexpr int kSampleRate = 22050;

enum class Sound : int {
    PistolShot, ShotgunShot, SmgShot, RifleShot, Reload, Footstep, Impact, Hurt, GuardDown, Pickup, Music,
};
inline constexpr int kSoundCount = 11;
std::string_view soundName(Sound sound);

std::vector<int16_t> synthesize(Sound sound);

} // namespace sw::game
