#include "audio_engine.hpp"

#include <AL/al.h>
#include <AL/alc.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

namespace sw::game {
namespace {

// OpenAL Soft opening a device on a machine with none makes ALSA print a page of errors
// to stderr. Look for something to play to first: a sound server's socket or a card.
bool audioOutputLikely() {
    if (std::getenv("PULSE_SERVER")) return true;
    std::error_code error;
    if (const char* runtime = std::getenv("XDG_RUNTIME_DIR")) {
        const std::filesystem::path dir(runtime);
        if (std::filesystem::exists(dir / "pulse" / "native", error) || std::filesystem::exists(dir / "pipewire-0", error))
            return true;
    }
    for (const auto& entry : std::filesystem::directory_iterator("/dev/snd", error))
        if (entry.path().filename().string().rfind("pcm", 0) == 0) return true;
    return false;
}

} // namespace

AudioEngine::AudioEngine(bool enabled, Volumes volumes) : volumes_(volumes) {
    if (!enabled) {
        status_ = "sound off";
        return;
    }
    if (!audioOutputLikely()) {
        status_ = "no audio device (no sound card, no PulseAudio or PipeWire server); playing silently";
        return;
    }
    setenv("ALSOFT_LOGLEVEL", "0", 0); // OpenAL Soft's own warnings are not the player's business
    ALCdevice* device = alcOpenDevice(nullptr);
    if (!device) {
        status_ = "no audio device; playing silently";
        return;
    }
    ALCcontext* context = alcCreateContext(device, nullptr);
    if (!context || !alcMakeContextCurrent(context)) {
        if (context) alcDestroyContext(context);
        alcCloseDevice(device);
        status_ = "the audio device would not open a context; playing silently";
        return;
    }
    device_ = device;
    context_ = context;
    alGetError();
    alGenBuffers(kSoundCount, buffers_.data());
    for (int s = 0; s < kSoundCount; ++s) {
        const std::vector<int16_t> pcm = synthesize(static_cast<Sound>(s));
        alBufferData(buffers_[size_t(s)], AL_FORMAT_MONO16, pcm.data(), static_cast<ALsizei>(pcm.size() * sizeof(int16_t)),
                     kSampleRate);
    }
    alGenSources(kVoices, voices_.data());
    alGenSources(1, &music_);
    for (unsigned voice : voices_) alSourcei(voice, AL_SOURCE_RELATIVE, AL_TRUE); // panned in listener space
    alSourcei(music_, AL_SOURCE_RELATIVE, AL_TRUE);
    alSourcei(music_, AL_LOOPING, AL_TRUE);
    alSourcei(music_, AL_BUFFER, static_cast<ALint>(buffers_[size_t(Sound::Music)]));
    if (alGetError() != AL_NO_ERROR) {
        status_ = "OpenAL refused the sound buffers; playing silently";
        release();
        return;
    }
    const char* name = alcGetString(device, ALC_DEVICE_SPECIFIER);
    status_ = std::string("sound on ") + (name ? name : "the default device");
    setVolumes(volumes);
}

AudioEngine::~AudioEngine() { release(); }

void AudioEngine::release() {
    if (!context_) return;
    alSourceStopv(kVoices, voices_.data());
    alSourceStop(music_);
    alDeleteSources(kVoices, voices_.data());
    alDeleteSources(1, &music_);
    alDeleteBuffers(kSoundCount, buffers_.data());
    alcMakeContextCurrent(nullptr);
    alcDestroyContext(static_cast<ALCcontext*>(context_));
    alcCloseDevice(static_cast<ALCdevice*>(device_));
    context_ = device_ = nullptr;
}

void AudioEngine::play(Sound sound, float pan, float gain) {
    ++played_;
    if (!context_) return;
    // Reuse a voice that has finished; failing that, the one started longest ago.
    int chosen = nextVoice_;
    for (int i = 0; i < kVoices; ++i) {
        const int candidate = (nextVoice_ + i) % kVoices;
        ALint state = AL_STOPPED;
        alGetSourcei(voices_[size_t(candidate)], AL_SOURCE_STATE, &state);
        if (state != AL_PLAYING) {
            chosen = candidate;
            break;
        }
    }
    nextVoice_ = (chosen + 1) % kVoices;
    const unsigned voice = voices_[size_t(chosen)];
    alSourceStop(voice);
    alSourcei(voice, AL_BUFFER, static_cast<ALint>(buffers_[size_t(sound)]));
    alSource3f(voice, AL_POSITION, std::clamp(pan, -1.0f, 1.0f), 0.0f, -1.0f);
    alSourcef(voice, AL_GAIN, std::max(0.0f, gain * volumes_.effects * volumes_.master));
    alSourcePlay(voice);
}

void AudioEngine::startMusic() {
    if (context_) alSourcePlay(music_);
}

void AudioEngine::setVolumes(const Volumes& volumes) {
    volumes_ = volumes;
    if (context_) alSourcef(music_, AL_GAIN, std::max(0.0f, volumes.music * volumes.master));
}

} // namespace sw::game
