#pragma once
// How a scene is rendered and shown, in one place: the output size, the tier, the post
// effects, the frames in flight that renderers and presenters share, vsync. The command
// line fills it (game/cli/render_flags.hpp); the pause menu changes it while a game runs.
#include "post_effect.hpp"

#include "sw/tiers/tier.hpp"

#include <cstdint>
#include <vector>

namespace sw::render {

struct RenderSettings {
    uint32_t width = 1280;
    uint32_t height = 720;
    uint32_t shadowMapSize = 2048;
    // Frames the CPU may record ahead of the GPU: every frame ring, per-frame buffer and
    // readback schedule of a renderer and its presenter takes it from here.
    uint32_t framesInFlight = 2;
    tiers::Tier tier = tiers::Tier::PS30;
    // The post effects asked for (post_effect.hpp); one a tier does not have is left out.
    std::vector<PostEffectChoice> post;
    bool vsync = true; // in a window
};

} // namespace sw::render
