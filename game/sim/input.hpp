#pragma once
// InputFrame: what the player does during one simulation step. The game samples the
// keyboard, mouse or gamepad once per step; replays store exactly these frames.
#include <glm/vec2.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace sw::game {

enum class Button : std::uint16_t {
    Left = 1u << 0,
    Right = 1u << 1,
    Jump = 1u << 2,
    Crouch = 1u << 3,
    Fire = 1u << 4,
    Reload = 1u << 5,
    NextWeapon = 1u << 6,
    PreviousWeapon = 1u << 7,
};
inline constexpr int kButtonCount = 8;
inline constexpr std::uint16_t kAllButtonsMask = (1u << kButtonCount) - 1u;

struct InputFrame {
    std::uint16_t buttons = 0;
    // Aim direction in the level's x-y plane (x right, y up); need not be unit length.
    // Zero means "aim where the character faces".
    glm::vec2 aim{0.0f, 0.0f};

    bool held(Button button) const { return (buttons & static_cast<std::uint16_t>(button)) != 0; }
    InputFrame& press(Button button) {
        buttons = static_cast<std::uint16_t>(buttons | static_cast<std::uint16_t>(button));
        return *this;
    }
    friend bool operator==(const InputFrame&, const InputFrame&) = default;
};

// Held now and not held in the previous step: one press, however long it is held.
inline bool pressedThisStep(const InputFrame& now, const InputFrame& previous, Button button) {
    return now.held(button) && !previous.held(button);
}

// "left", "right", "jump", "crouch", "fire", "reload", "next", "prev".
std::string_view buttonName(Button button);
std::optional<Button> buttonFromName(std::string_view name);
// "none" or names joined by '+', in bit order: "right+jump+fire".
std::string buttonsToText(std::uint16_t buttons);

} // namespace sw::game
