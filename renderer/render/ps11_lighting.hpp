#pragma once
// The names of ps1.1's two ways of lighting, with no Vulkan behind them: the command
// line, the summary and the settings file spell them so (render_settings.hpp uses them).
#include <optional>
#include <string_view>

namespace sw::render {

// How ps1.1 lights a surface. In one pass (the default, as shipped DirectX 8 paths did):
// the sun per pixel through the normal map with its shadow tap, the nearest point light
// per pixel from its falloff volume, the other lights and the highlight per vertex. In
// several: the normal map's highlight and the nearest point light each in an additive
// pass of their own, the better image where a pass is cheap.
enum class Ps11Lighting { SinglePass, Multipass };

struct Ps11LightingName {
    Ps11Lighting lighting;
    const char* name; // as --ps11-lighting and the summary spell it
};
inline constexpr Ps11LightingName kPs11LightingNames[] = {{Ps11Lighting::SinglePass, "single"},
                                                          {Ps11Lighting::Multipass, "multipass"}};

// The lighting a name spells, if any.
inline std::optional<Ps11Lighting> ps11LightingNamed(std::string_view name) {
    for (const Ps11LightingName& entry : kPs11LightingNames)
        if (name == entry.name) return entry.lighting;
    return std::nullopt;
}

inline const char* ps11LightingName(Ps11Lighting lighting) {
    for (const Ps11LightingName& entry : kPs11LightingNames)
        if (entry.lighting == lighting) return entry.name;
    return "?";
}

} // namespace sw::render
