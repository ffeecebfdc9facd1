#pragma once
// How a tier adds up its lights over what the lit pass drew. ps2.0 and ps3.0 light each
// surface in the lit pass itself, and so does ps1.1 by default (render_settings.hpp).
// ps1.1's multipass lighting (Ps11Lighting::Multipass) spends more passes on a better
// image: the normal-mapped highlight in a pass of its own, and each point light it lights
// per pixel in an additive pass scissored to the light's reach (the rest are lit per
// vertex).
#include "draw_recorder.hpp"
#include "frame_statistics.hpp"
#include "render_settings.hpp"
#include "scene_pass_context.hpp"
#include "view.hpp"

#include <functional>
#include <memory>
#include <vector>

namespace sw::render {

// What the lit pass hands a strategy once its own draws are recorded.
struct LitRecording {
    const ScenePassContext& scene;
    DrawRecorder& draws;
    const std::vector<const Draw*>& visible;
    const std::vector<uint32_t>& lightMasks; // per visible draw, the point lights that reach it
    const FrameLighting& lighting;
    VkExtent2D extent;
    FrameStatistics& stats;
    VkPipeline& bound;                               // the pipeline bound last
    const std::function<void(uint32_t)>& bindLights; // binds the light block of a mask
};

class LightingStrategy {
public:
    virtual ~LightingStrategy() = default;
    // Of the frame's `pointLights` (nearest first), how many the extra passes light per
    // pixel: the lit pass's vertex lighting skips those (LightUniforms::lightCount.y).
    virtual uint32_t lightsInPasses(uint32_t pointLights) const = 0;
    virtual void recordExtraPasses(LitRecording& lit) const = 0;
};

// The strategy of a tier: the lit pass alone, or ps1.1's additive passes.
std::unique_ptr<LightingStrategy> lightingStrategyFor(tiers::Tier tier, Ps11Lighting ps11Lighting);

} // namespace sw::render
