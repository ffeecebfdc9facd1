#pragma once
// Sound through OpenAL: a pool of voices for effects, one looping music source, and
// three volumes. Without an audio device (a server, CI, a muted run) it says so once and
// every call does nothing: the game never fails for want of sound.
#include "sound_synth.hpp"

#include <array>
#include <string>

namespace sw::game {

struct Volumes {
    float master = 0.8f, music = 0.5f, effects = 1.0f;
};

class AudioEngine {
public:
    // `enabled` false: silent without touching OpenAL. Otherwise the default device.
    explicit AudioEngine(bool enabled, Volumes volumes = {});
    ~AudioEngine();
    AudioEngine(const AudioEngine&) = delete;
    AudioEngine& operator=(const AudioEngine&) = delete;

    bool active() const { return context_ != nullptr; }
    const std::string& status() const { return status_; } // what happened at start-up, for the log

    // `pan` -1 (left) to 1 (right), `gain` relative to the effects volume. When every
    // voice is busy the oldest is cut: a new shot matters more than an old echo.
    void play(Sound sound, float pan = 0.0f, float gain = 1.0f);
    void startMusic();
    void setVolumes(const Volumes& volumes);
    uint64_t played() const { return played_; } // effects started (also counted when silent)

private:
    void release();
    static constexpr int kVoices = 16;
    void* device_ = nullptr;  // ALCdevice
    void* context_ = nullptr; // ALCcontext
    std::array<unsigned, kSoundCount> buffers_{};
    std::array<unsigned, kVoices> voices_{};
    unsigned music_ = 0;
    int nextVoice_ = 0;
    Volumes volumes_;
    std::string status_;
    uint64_t played_ = 0;
};

} // namespace sw::game
