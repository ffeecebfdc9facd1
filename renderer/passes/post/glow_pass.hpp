#pragma once
// The glow post effect (ps2.0 and ps3.0), through render-to-texture: what is brighter
// than a threshold (light strips, lamps, the exit sign, hot highlights) is taken to half
// resolution, blurred across and down, and added back over the frame:
//   bright pass: one bilinear tap at half resolution (it averages 2x2 texels) minus the
//                threshold, keeping the hue;
//   blur: two separable passes, 5 taps (1 4 6 4 1) at ps2.0, 9 taps (binomial, 17 texels
//         wide with the spacing) at ps3.0;
//   combine: the frame plus the blurred glow times its strength.
// ps1.1 has none: its 8 slots and 4 interpolated reads do not make a blur worth having.
#include "fullscreen.hpp"
#include "post_effect.hpp"
#include "single_set.hpp"

#include <array>

namespace sw::render {

// The one table of the glow's settings.
struct GlowSettings {
    float threshold = 0.65f; // luminance (linear) above which a pixel glows
    float strength = 2.5f;   // the blurred glow's weight when added back
    float spacing = 2.0f;    // blur taps this many half-resolution texels apart
};
inline constexpr GlowSettings kGlowSettings{};

bool tierHasGlow(tiers::Tier tier);

class GlowPass : public PostEffect {
public:
    explicit GlowPass(const PostEffectSetup& setup);
    void declare(FrameState& frame) override;

private:
    enum Step { Bright, BlurAcross, BlurDown, Combine, kSteps };
    // One full-screen step into `target` (cleared of nothing: every pixel is written).
    graph::ImageRef step(FrameState& frame, Step which, std::span<const graph::ImageRef> sources, graph::ImageRef target,
                         glm::vec2 texelStep);

    vk::Context& context_;
    VkFormat colorFormat_;
    FullScreenTriangle triangle_;
    vk::Sampler sampler_;
    std::array<vk::SingleSet, kSteps> sets_;
    std::array<vk::Pipeline, kSteps> pipelines_;
};

} // namespace sw::render
