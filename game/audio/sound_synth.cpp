#include "sound_synth.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace sw::game {
namespace {

constexpr std::array<std::string_view, kSoundCount> kNames = {
    "pistol shot", "shotgun shot", "smg shot", "rifle shot", "reload", "footstep", "impact", "hurt", "guard down", "pickup", "music"};

// A small LCG: the same noise every run, so every build sounds the same.
class Noise {
public:
    explicit Noise(uint32_t seed) : state_(seed) {}
    float next() {
        state_ = state_ * 1664525u + 1013904223u;
        return static_cast<float>(state_ >> 8) / static_cast<float>(1u << 24) * 2.0f - 1.0f;
    }

private:
    uint32_t state_;
};

struct Buffer {
    std::vector<float> samples;
    explicit Buffer(float seconds) : samples(static_cast<size_t>(seconds * kSampleRate), 0.0f) {}
    float time(size_t i) const { return static_cast<float>(i) / kSampleRate; }
};

// Noise through a one-pole low-pass, shaped by an exponential decay: shots and thumps.
void addBurst(Buffer& b, uint32_t seed, float start, float decaySeconds, float cutoffHz, float gain) {
    Noise noise(seed);
    const float alpha = 1.0f - std::exp(-2.0f * std::numbers::pi_v<float> * cutoffHz / kSampleRate);
    float low = 0.0f;
    for (size_t i = static_cast<size_t>(start * kSampleRate); i < b.samples.size(); ++i) {
        const float t = b.time(i) - start;
        low += alpha * (noise.next() - low);
        b.samples[i] += gain * low * std::exp(-t / decaySeconds);
    }
}

// A decaying sine (with an optional downward sweep): clicks, pings, the body of a shot.
void addTone(Buffer& b, float start, float hz, float sweepHz, float decaySeconds, float gain) {
    float phase = 0.0f;
    for (size_t i = static_cast<size_t>(start * kSampleRate); i < b.samples.size(); ++i) {
        const float t = b.time(i) - start;
        const float frequency = std::max(20.0f, hz - sweepHz * t);
        phase += 2.0f * std::numbers::pi_v<float> * frequency / kSampleRate;
        b.samples[i] += gain * std::sin(phase) * std::exp(-t / decaySeconds);
    }
}

// The music: a slow minor drone with a pulsing bass, four bars, seamless as a loop
// (every partial completes whole cycles in the loop's length).
void addMusic(Buffer& b) {
    const float length = static_cast<float>(b.samples.size()) / kSampleRate;
    const float roots[4] = {55.0f, 55.0f, 65.41f, 49.0f}; // A1 A1 C2 G1
    for (size_t i = 0; i < b.samples.size(); ++i) {
        const float t = b.time(i);
        const int bar = std::min(3, static_cast<int>(t / (length / 4)));
        const float barTime = t - static_cast<float>(bar) * (length / 4);
        const float beat = std::fmod(barTime, length / 16);
        const float pulse = std::exp(-beat * 6.0f);
        auto cycle = [&](float hz) { return std::round(hz * length) / length; }; // whole cycles per loop
        float v = 0.35f * pulse * std::sin(2.0f * std::numbers::pi_v<float> * cycle(roots[bar]) * t);
        v += 0.10f * std::sin(2.0f * std::numbers::pi_v<float> * cycle(110.0f) * t);
        v += 0.06f * std::sin(2.0f * std::numbers::pi_v<float> * cycle(130.81f) * t) *
             (0.5f + 0.5f * std::sin(2.0f * std::numbers::pi_v<float> * t / length));
        b.samples[i] += v;
    }
}

std::vector<int16_t> toPcm(const Buffer& b) {
    float peak = 0.0f;
    for (float s : b.samples) peak = std::max(peak, std::abs(s));
    const float scale = peak > 0.0f ? 0.9f / peak : 0.0f; // every sound normalised to -1 dBFS; the mixer sets loudness
    std::vector<int16_t> pcm(b.samples.size());
    for (size_t i = 0; i < pcm.size(); ++i) pcm[i] = static_cast<int16_t>(std::lround(b.samples[i] * scale * 32767.0f));
    return pcm;
}

} // namespace

std::string_view soundName(Sound sound) { return kNames[static_cast<size_t>(sound)]; }

std::vector<int16_t> synthesize(Sound sound) {
    switch (sound) {
    case Sound::PistolShot: {
        Buffer b(0.35f);
        addBurst(b, 11, 0.0f, 0.05f, 3000.0f, 1.0f);
        addTone(b, 0.0f, 180.0f, 300.0f, 0.06f, 0.6f);
        return toPcm(b);
    }
    case Sound::ShotgunShot: {
        Buffer b(0.7f);
        addBurst(b, 12, 0.0f, 0.14f, 1600.0f, 1.0f);
        addTone(b, 0.0f, 90.0f, 80.0f, 0.15f, 0.8f);
        return toPcm(b);
    }
    case Sound::SmgShot: {
        Buffer b(0.18f);
        addBurst(b, 13, 0.0f, 0.025f, 4500.0f, 1.0f);
        addTone(b, 0.0f, 260.0f, 600.0f, 0.03f, 0.4f);
        return toPcm(b);
    }
    case Sound::RifleShot: {
        Buffer b(0.6f);
        addBurst(b, 14, 0.0f, 0.03f, 6000.0f, 1.0f);
        addBurst(b, 15, 0.02f, 0.2f, 900.0f, 0.5f); // the echo off the hull
        return toPcm(b);
    }
    case Sound::Reload: {
        Buffer b(0.5f);
        addTone(b, 0.0f, 1800.0f, 0.0f, 0.012f, 0.8f);
        addBurst(b, 16, 0.0f, 0.01f, 5000.0f, 0.4f);
        addTone(b, 0.32f, 1400.0f, 0.0f, 0.015f, 1.0f);
        addBurst(b, 17, 0.32f, 0.015f, 5000.0f, 0.5f);
        return toPcm(b);
    }
    case Sound::Footstep: {
        Buffer b(0.12f);
        addBurst(b, 18, 0.0f, 0.02f, 500.0f, 1.0f);
        addTone(b, 0.0f, 2400.0f, 0.0f, 0.008f, 0.15f); // the grating rings a little
        return toPcm(b);
    }
    case Sound::Impact: {
        Buffer b(0.4f);
        addBurst(b, 19, 0.0f, 0.01f, 7000.0f, 0.6f);
        addTone(b, 0.0f, 2100.0f, 0.0f, 0.09f, 0.5f);
        addTone(b, 0.0f, 3170.0f, 0.0f, 0.06f, 0.3f);
        return toPcm(b);
    }
    case Sound::Hurt: {
        Buffer b(0.3f);
        addTone(b, 0.0f, 320.0f, 500.0f, 0.1f, 1.0f);
        addBurst(b, 20, 0.0f, 0.05f, 1200.0f, 0.3f);
        return toPcm(b);
    }
    case Sound::GuardDown: {
        Buffer b(0.8f);
        addTone(b, 0.0f, 200.0f, 150.0f, 0.2f, 0.7f);
        addBurst(b, 21, 0.35f, 0.08f, 400.0f, 1.0f); // the body hits the deck
        return toPcm(b);
    }
    case Sound::Pickup: {
        Buffer b(0.3f);
        addTone(b, 0.0f, 880.0f, 0.0f, 0.06f, 0.7f);
        addTone(b, 0.08f, 1320.0f, 0.0f, 0.08f, 0.7f);
        return toPcm(b);
    }
    case Sound::Music: {
        Buffer b(8.0f);
        addMusic(b);
        return toPcm(b);
    }
    }
    return {};
}

} // namespace sw::game
