#include "sim/input.hpp"

#include <array>

namespace sw::game {
namespace {

struct NamedButton {
    Button button;
    std::string_view name;
};

// Bit order: buttonsToText writes names in this order.
constexpr std::array<NamedButton, kButtonCount> kButtonNames{{
    {Button::Left, "left"},
    {Button::Right, "right"},
    {Button::Jump, "jump"},
    {Button::Crouch, "crouch"},
    {Button::Fire, "fire"},
    {Button::Reload, "reload"},
    {Button::NextWeapon, "next"},
    {Button::PreviousWeapon, "prev"},
}};

} // namespace

std::string_view buttonName(Button button) {
    for (const auto& named : kButtonNames)
        if (named.button == button) return named.name;
    return "?";
}

std::optional<Button> buttonFromName(std::string_view name) {
    for (const auto& named : kButtonNames)
        if (named.name == name) return named.button;
    return std::nullopt;
}

std::string buttonsToText(std::uint16_t buttons) {
    std::string text;
    for (const auto& named : kButtonNames) {
        if ((buttons & static_cast<std::uint16_t>(named.button)) == 0) continue;
        if (!text.empty()) text += '+';
        text += named.name;
    }
    return text.empty() ? std::string("none") : text;
}

} // namespace sw::game
