#pragma once
// A seeded random player for the soak (`sweetwater --headless --random-input SEED`): per
// 60 Hz step the buttons a restless player holds (runs, jumps, bursts of fire, reloads,
// weapon switches) and an aim that wanders; per frame what it does outside the world
// (pausing, and switching the tier, the post effects or the ps1.1 lighting as the pause
// menu does; in a window, resizing and minimising it). The same seed gives the same play on every machine (Pcg32 only).
#include "sim/input.hpp"
#include "sim/rng.hpp"

#include <vulkan/vulkan.h>

#include <cstdint>

namespace sw::game {

enum class SoakAction { None, Pause, SwitchTier, SwitchPost, SwitchLighting, Resize, Minimise };

class RandomPlayer {
public:
    // `windowed`: the player also resizes and minimises the window.
    explicit RandomPlayer(uint64_t seed, bool windowed = false);

    InputFrame nextStep();
    // Once a frame, before its steps.
    SoakAction nextFrame();
    // How long a pause lasts, in frames (the menu is shown, the world waits).
    uint32_t pauseFrames();
    // How long a minimise lasts, in frames, and the size a resize asks for.
    uint32_t minimisedFrames();
    VkExtent2D windowSize();
    // A uniform pick in [0, count), for the choices an action makes (which tier).
    uint32_t pick(uint32_t count) { return rng_.nextBelow(count); }

private:
    Pcg32 rng_;
    bool windowed_;
    uint16_t moving_ = 0;   // Left, Right or none, held for a run
    uint32_t runSteps_ = 0; // left in this run
    uint32_t fireSteps_ = 0; // left in this burst
    glm::vec2 aim_{1.0f, 0.0f};
};

} // namespace sw::game
