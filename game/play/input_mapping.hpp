#pragma once
// From devices to the game's input: keys through the player's bindings, and a gamepad
// in GLFW's standard layout. Pure functions, so bindings and the gamepad mapping are
// tested without a window.
#include "settings/settings.hpp"
#include "sim/input.hpp"

#include "window.hpp"

#include <functional>

namespace sw::game {

using KeyDown = std::function<bool(int glfwKey)>;

bool actionHeld(const Settings& settings, Action action, const KeyDown& keyDown);

// One simulation step's input. `fireHeld` adds the mouse button to the bound keys.
// Gamepad: left stick or d-pad move (and tilt the aim), A jumps, B or stick-down
// crouches, X or the right trigger fires, Y reloads, the bumpers switch weapons.
InputFrame gameInput(const Settings& settings, const KeyDown& keyDown, bool fireHeld,
                     const render::GamepadSnapshot& pad, int facing);

// Whether the pause button (bound keys, or the gamepad's start) is down now.
bool pauseHeld(const Settings& settings, const KeyDown& keyDown, const render::GamepadSnapshot& pad);

} // namespace sw::game
