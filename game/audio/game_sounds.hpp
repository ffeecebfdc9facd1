#pragma once
// Which sounds a step of the game makes: shots by weapon, reloads, impacts, hurt, a
// guard going down, pickups, and the player's footsteps while running. Pure: the cues
// are data, so tests check them without an audio device.
#include "sound_synth.hpp"
#include "sim/world.hpp"

#include <vector>

namespace sw::game {

struct SoundCue {
    Sound sound;
    float pan = 0.0f;  // -1 left to 1 right of the player
    float gain = 1.0f;
};

class GameSounds {
public:
    // The cues of the step `world` has just run.
    std::vector<SoundCue> cues(const World& world);

private:
    int stepsToNextFootstep_ = 0;
};

Sound shotSound(WeaponId weapon);

} // namespace sw::game
