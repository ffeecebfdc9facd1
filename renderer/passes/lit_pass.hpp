#pragma once
// The lit pass: the tier's shading of every draw in view, nearest first, into the scene's
// colour (sRGB, so the shaders work in linear light) and depth, both cleared. Each draw
// binds the block of the point lights that reach it (light_sets.hpp) and the variant
// compiled for that many lights; the tier's lighting strategy adds its extra passes.
#include "frame_state.hpp"
#include "lighting_strategy.hpp"

namespace sw::render {

// Where nothing is drawn.
inline constexpr VkClearColorValue kBackground{{0.020f, 0.024f, 0.030f, 1.0f}};

class LitPass {
public:
    LitPass(tiers::Tier tier, Ps11Lighting ps11Lighting)
        : lighting_(lightingStrategyFor(tier, ps11Lighting)), ps11Multipass_(litInSeveralPasses(tier, ps11Lighting)) {}

    // Sets how many of the frame's point lights the lighting's extra passes light per
    // pixel, before the light blocks are written.
    void prepareLights(gpu::LightUniforms& lights) const {
        lights.lightCount.y = static_cast<float>(lighting_->lightsInPasses(static_cast<uint32_t>(lights.lightCount.x)));
    }

    // Creates the scene's colour and depth and sets frame.color and frame.depth.
    void declare(FrameState& frame, const ScenePassContext& scene);

private:
    std::unique_ptr<LightingStrategy> lighting_;
    bool ps11Multipass_;
};

} // namespace sw::render
