#include "key_names.hpp"

#include <GLFW/glfw3.h>

#include <array>
#include <utility>

namespace sw::game {
namespace {

struct NamedKey {
    std::string_view name;
    int code;
};

// Letters and digits are generated; these are the keys with longer names.
constexpr std::array kNamedKeys = {
    NamedKey{"SPACE", GLFW_KEY_SPACE},         NamedKey{"ESCAPE", GLFW_KEY_ESCAPE},
    NamedKey{"ENTER", GLFW_KEY_ENTER},         NamedKey{"TAB", GLFW_KEY_TAB},
    NamedKey{"BACKSPACE", GLFW_KEY_BACKSPACE}, NamedKey{"LEFT", GLFW_KEY_LEFT},
    NamedKey{"RIGHT", GLFW_KEY_RIGHT},         NamedKey{"UP", GLFW_KEY_UP},
    NamedKey{"DOWN", GLFW_KEY_DOWN},           NamedKey{"LEFT_SHIFT", GLFW_KEY_LEFT_SHIFT},
    NamedKey{"RIGHT_SHIFT", GLFW_KEY_RIGHT_SHIFT}, NamedKey{"LEFT_CONTROL", GLFW_KEY_LEFT_CONTROL},
    NamedKey{"RIGHT_CONTROL", GLFW_KEY_RIGHT_CONTROL}, NamedKey{"LEFT_ALT", GLFW_KEY_LEFT_ALT},
    NamedKey{"RIGHT_ALT", GLFW_KEY_RIGHT_ALT}, NamedKey{"COMMA", GLFW_KEY_COMMA},
    NamedKey{"PERIOD", GLFW_KEY_PERIOD},       NamedKey{"SLASH", GLFW_KEY_SLASH},
    NamedKey{"SEMICOLON", GLFW_KEY_SEMICOLON}, NamedKey{"F1", GLFW_KEY_F1},
    NamedKey{"F2", GLFW_KEY_F2},               NamedKey{"F3", GLFW_KEY_F3},
    NamedKey{"F4", GLFW_KEY_F4},               NamedKey{"F5", GLFW_KEY_F5},
};

} // namespace

std::optional<int> keyCode(std::string_view name) {
    if (name.size() == 1) {
        const char c = name[0];
        if (c >= 'A' && c <= 'Z') return GLFW_KEY_A + (c - 'A');
        if (c >= '0' && c <= '9') return GLFW_KEY_0 + (c - '0');
    }
    for (const NamedKey& key : kNamedKeys)
        if (key.name == name) return key.code;
    return std::nullopt;
}

std::string keyName(int code) {
    if (code >= GLFW_KEY_A && code <= GLFW_KEY_Z) return std::string(1, static_cast<char>('A' + (code - GLFW_KEY_A)));
    if (code >= GLFW_KEY_0 && code <= GLFW_KEY_9) return std::string(1, static_cast<char>('0' + (code - GLFW_KEY_0)));
    for (const NamedKey& key : kNamedKeys)
        if (key.code == code) return std::string(key.name);
    return {};
}

} // namespace sw::game
