#include "input_mapping.hpp"

#include <GLFW/glfw3.h>

#include <cmath>

namespace sw::game {
namespace {

constexpr float kStickDeadZone = 0.35f; // below this a worn stick's rest position reads as centred
constexpr float kAimTilt = 0.7f;        // how far up or down the aim keys tilt it

bool button(const render::GamepadSnapshot& pad, int index) { return pad.connected && pad.buttons[size_t(index)]; }
float axis(const render::GamepadSnapshot& pad, int index) { return pad.connected ? pad.axes[size_t(index)] : 0.0f; }

} // namespace

bool actionHeld(const Settings& settings, Action action, const KeyDown& keyDown) {
    for (int key : settings.keys(action))
        if (keyDown(key)) return true;
    return false;
}

InputFrame gameInput(const Settings& settings, const KeyDown& keyDown, bool fireHeld, const render::GamepadSnapshot& pad,
                     int facing) {
    const float stickX = axis(pad, GLFW_GAMEPAD_AXIS_LEFT_X), stickY = axis(pad, GLFW_GAMEPAD_AXIS_LEFT_Y);
    InputFrame input;
    auto held = [&](Action action) { return actionHeld(settings, action, keyDown); };
    if (held(Action::Left) || button(pad, GLFW_GAMEPAD_BUTTON_DPAD_LEFT) || stickX < -kStickDeadZone) input.press(Button::Left);
    if (held(Action::Right) || button(pad, GLFW_GAMEPAD_BUTTON_DPAD_RIGHT) || stickX > kStickDeadZone)
        input.press(Button::Right);
    if (held(Action::Jump) || button(pad, GLFW_GAMEPAD_BUTTON_A)) input.press(Button::Jump);
    if (held(Action::Crouch) || button(pad, GLFW_GAMEPAD_BUTTON_B) || button(pad, GLFW_GAMEPAD_BUTTON_DPAD_DOWN) ||
        stickY > 0.8f)
        input.press(Button::Crouch);
    if (fireHeld || held(Action::Fire) || button(pad, GLFW_GAMEPAD_BUTTON_X) || axis(pad, GLFW_GAMEPAD_AXIS_RIGHT_TRIGGER) > 0.0f)
        input.press(Button::Fire);
    if (held(Action::Reload) || button(pad, GLFW_GAMEPAD_BUTTON_Y)) input.press(Button::Reload);
    if (held(Action::NextWeapon) || button(pad, GLFW_GAMEPAD_BUTTON_RIGHT_BUMPER)) input.press(Button::NextWeapon);
    if (held(Action::PreviousWeapon) || button(pad, GLFW_GAMEPAD_BUTTON_LEFT_BUMPER)) input.press(Button::PreviousWeapon);
    // Aim from the facing direction, tilted by the aim keys or the left stick's vertical.
    float tilt = held(Action::AimUp) ? kAimTilt : held(Action::AimDown) ? -kAimTilt : 0.0f;
    if (std::abs(stickY) > kStickDeadZone && stickY < 0.8f) tilt = -stickY; // stick y is down
    input.aim = glm::vec2(static_cast<float>(facing), tilt);
    return input;
}

bool pauseHeld(const Settings& settings, const KeyDown& keyDown, const render::GamepadSnapshot& pad) {
    return actionHeld(settings, Action::Pause, keyDown) || button(pad, GLFW_GAMEPAD_BUTTON_START);
}

} // namespace sw::game
