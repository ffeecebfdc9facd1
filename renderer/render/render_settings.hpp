#pragma once
// How a scene is rendered and shown, in one place: the output size, the tier and how
// ps1.1 lights, the post effects, the frames in flight that renderers and presenters
// share, vsync. The command line fills it (game/cli/render_flags.hpp); the pause menu
// changes it while a game runs.
#include "post_effect.hpp"

#include "sw/tiers/tier.hpp"

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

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

// Whether a tier lights in several passes with that lighting: ps1.1's multipass only.
inline bool litInSeveralPasses(tiers::Tier tier, Ps11Lighting lighting) {
    return tier == tiers::Tier::PS11 && lighting == Ps11Lighting::Multipass;
}

struct RenderSettings {
    uint32_t width = 1280;
    uint32_t height = 720;
    uint32_t shadowMapSize = 2048;
    // Frames the CPU may record ahead of the GPU: every frame ring, per-frame buffer and
    // readback schedule of a renderer and its presenter takes it from here.
    uint32_t framesInFlight = 2;
    tiers::Tier tier = tiers::Tier::PS30;
    Ps11Lighting ps11Lighting = Ps11Lighting::SinglePass; // the other tiers always light in one pass
    // The 3D frame and its post effects render at this times the output's size (0.5 to 1)
    // and are upscaled before the HUD (upscale_pass.hpp): a quality axis like the tier.
    float renderScale = 1.0f;
    // The post effects asked for (post_effect.hpp); one a tier does not have is left out.
    std::vector<PostEffectChoice> post;
    bool vsync = true; // in a window

    bool operator==(const RenderSettings&) const = default;
};

} // namespace sw::render
