#pragma once
// Key names as a settings file spells them ("A", "SPACE", "LEFT_CONTROL"), and the GLFW
// key codes they stand for. The table is the one place both directions come from.
#include <optional>
#include <string>
#include <string_view>

namespace sw::game {

std::optional<int> keyCode(std::string_view name);  // nullopt: not a key we know
std::string keyName(int code);                      // "" for a code without a name

} // namespace sw::game
