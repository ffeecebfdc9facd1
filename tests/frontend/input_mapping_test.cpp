// Keys through the bindings and the gamepad's standard layout into the game's input.
#include "play/input_mapping.hpp"

#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include <set>

using namespace sw::game;

namespace {

KeyDown keys(std::set<int> down) {
    return [down](int key) { return down.count(key) > 0; };
}

} // namespace

TEST(InputMapping, DefaultBindings) {
    const Settings settings;
    const sw::render::GamepadSnapshot none;
    const InputFrame input = gameInput(settings, keys({GLFW_KEY_D, GLFW_KEY_SPACE, GLFW_KEY_J}), false, none, 1);
    EXPECT_TRUE(input.held(Button::Right));
    EXPECT_TRUE(input.held(Button::Jump));
    EXPECT_TRUE(input.held(Button::Fire));
    EXPECT_FALSE(input.held(Button::Left));
    EXPECT_EQ(input.aim, glm::vec2(1.0f, 0.0f));
    EXPECT_TRUE(gameInput(settings, keys({}), true, none, -1).held(Button::Fire)); // the mouse button
    EXPECT_GT(gameInput(settings, keys({GLFW_KEY_I}), false, none, -1).aim.y, 0.0f);
}

TEST(InputMapping, ReboundKeysReplaceTheDefaults) {
    Settings settings;
    settings.bindings[static_cast<size_t>(Action::Jump)] = {GLFW_KEY_K};
    settings.bindings[static_cast<size_t>(Action::AimDown)] = {GLFW_KEY_L};
    const sw::render::GamepadSnapshot none;
    EXPECT_FALSE(gameInput(settings, keys({GLFW_KEY_SPACE}), false, none, 1).held(Button::Jump));
    EXPECT_TRUE(gameInput(settings, keys({GLFW_KEY_K}), false, none, 1).held(Button::Jump));
    EXPECT_TRUE(pauseHeld(settings, keys({GLFW_KEY_ESCAPE}), none));
}

TEST(InputMapping, GamepadStandardLayout) {
    const Settings settings;
    sw::render::GamepadSnapshot pad;
    pad.connected = true;
    pad.axes[GLFW_GAMEPAD_AXIS_LEFT_X] = -0.9f;
    pad.axes[GLFW_GAMEPAD_AXIS_LEFT_Y] = -0.5f; // up a little: aim up
    pad.axes[GLFW_GAMEPAD_AXIS_RIGHT_TRIGGER] = 0.6f;
    pad.buttons[GLFW_GAMEPAD_BUTTON_A] = true;
    pad.buttons[GLFW_GAMEPAD_BUTTON_RIGHT_BUMPER] = true;
    const InputFrame input = gameInput(settings, keys({}), false, pad, -1);
    EXPECT_TRUE(input.held(Button::Left));
    EXPECT_TRUE(input.held(Button::Jump));
    EXPECT_TRUE(input.held(Button::Fire));
    EXPECT_TRUE(input.held(Button::NextWeapon));
    EXPECT_FALSE(input.held(Button::Crouch));
    EXPECT_GT(input.aim.y, 0.0f);
    // A stick at rest inside the dead zone, and the trigger released (-1): nothing.
    sw::render::GamepadSnapshot rest;
    rest.connected = true;
    rest.axes = {0.2f, -0.2f, 0.0f, 0.0f, -1.0f, -1.0f};
    EXPECT_EQ(gameInput(settings, keys({}), false, rest, 1).buttons, 0);
    pad.buttons[GLFW_GAMEPAD_BUTTON_START] = true;
    EXPECT_TRUE(pauseHeld(settings, keys({}), pad));
    // A disconnected pad's stale values are ignored.
    pad.connected = false;
    EXPECT_EQ(gameInput(settings, keys({}), false, pad, 1).buttons, 0);
}
