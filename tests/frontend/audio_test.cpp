// Sound: every synthesised sound is audible, unclipped and the same each run; the
// music loops without a click; the engine never fails without a device; and a step's
// events become the right cues, panned and attenuated by distance.
#include "audio/audio_engine.hpp"
#include "audio/game_sounds.hpp"

#include "sim/test_level.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace sw::game;

TEST(SoundSynth, EverySoundIsAudibleUnclippedAndRepeatable) {
    for (int s = 0; s < kSoundCount; ++s) {
        const Sound sound = static_cast<Sound>(s);
        const std::vector<int16_t> pcm = synthesize(sound);
        ASSERT_GT(pcm.size(), size_t{kSampleRate / 20}) << soundName(sound);
        int peak = 0;
        for (int16_t v : pcm) peak = std::max(peak, std::abs(int(v)));
        EXPECT_NEAR(peak, 0.9 * 32767, 2) << soundName(sound) << " is normalised to -1 dBFS";
        EXPECT_EQ(pcm, synthesize(sound)) << soundName(sound) << " differs between runs";
    }
}

TEST(SoundSynth, EffectsDecayToSilenceAndTheMusicLoopsSeamlessly) {
    for (Sound sound : {Sound::PistolShot, Sound::ShotgunShot, Sound::Impact, Sound::Reload}) {
        const auto pcm = synthesize(sound);
        EXPECT_LT(std::abs(int(pcm.back())), 600) << soundName(sound) << " ends in a click";
    }
    const auto music = synthesize(Sound::Music);
    EXPECT_EQ(music.size(), size_t{8 * kSampleRate});
    // The jump from the last sample to the first is no bigger than the loop's usual step.
    int largestStep = 0;
    for (size_t i = 1; i < music.size(); ++i) largestStep = std::max(largestStep, std::abs(music[i] - music[i - 1]));
    EXPECT_LE(std::abs(music.front() - music.back()), largestStep);
}

TEST(AudioEngine, OffOrWithoutADeviceEveryCallIsHarmless) {
    AudioEngine off(false);
    EXPECT_FALSE(off.active());
    EXPECT_EQ(off.status(), "sound off");
    off.startMusic();
    off.play(Sound::RifleShot, 3.0f, -1.0f); // out-of-range pan and gain are clamped, not errors
    off.setVolumes({0.0f, 0.0f, 0.0f});
    EXPECT_EQ(off.played(), 1u);
    // With OpenAL: whatever this machine has (often no device in CI), it must not throw.
    AudioEngine real(true);
    EXPECT_FALSE(real.status().empty());
    for (int s = 0; s < 40; ++s) real.play(static_cast<Sound>(s % (kSoundCount - 1)), 0.5f, 0.2f); // more than the voices
    EXPECT_EQ(real.played(), 40u);
}

TEST(GameSounds, AShotAndFootstepsBecomeCues) {
    World world(makeTestLevel(), loadWeaponTable(SW_WEAPONS_JSON), 3);
    GameSounds sounds;
    InputFrame nothing;
    for (int i = 0; i < 30; ++i) world.step(nothing); // settle on the floor
    sounds.cues(world);
    InputFrame fire;
    fire.press(Button::Fire);
    world.step(fire);
    const auto shot = sounds.cues(world);
    ASSERT_FALSE(shot.empty());
    EXPECT_EQ(shot.front().sound, shotSound(world.player().arsenal.current));
    EXPECT_FLOAT_EQ(shot.front().pan, 0.0f); // the player's own shot is centred
    EXPECT_FLOAT_EQ(shot.front().gain, 1.0f);

    InputFrame run;
    run.press(Button::Right);
    int footsteps = 0, steps = 0;
    for (; steps < 120; ++steps) {
        world.step(run);
        for (const SoundCue& cue : sounds.cues(world)) footsteps += cue.sound == Sound::Footstep;
    }
    EXPECT_GE(footsteps, 120 / 18 - 1);
    EXPECT_LE(footsteps, 120 / 18 + 1);
}
