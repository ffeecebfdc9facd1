#pragma once
// The post effects by name, in the order they apply, and whether each takes a file: all
// that a settings file or a menu needs to know of them, with no Vulkan behind it, so the
// settings parser stands alone (and is fuzzed alone). post_effects.cpp builds its table
// of kinds on this one and checks, at compile time, that the two agree.
#include <array>
#include <string_view>

namespace sw::render {

struct PostEffectName {
    std::string_view name; // the command-line flag is --name
    bool takesFile;        // its flag takes a file (the grade's .cube); else a plain switch
};

inline constexpr std::array kPostEffectNames{
    PostEffectName{"edges", false},
    PostEffectName{"glow", false},
    PostEffectName{"grade", true},
};

// A post effect a menu switches on and off: one without a file.
inline constexpr bool isSwitchedPostEffect(std::string_view name) {
    for (const PostEffectName& effect : kPostEffectNames)
        if (effect.name == name) return !effect.takesFile;
    return false;
}

} // namespace sw::render
