#pragma once
// The glow post effect (ps2.0 and ps3.0): what is brighter than a threshold (light strips,
// lamps, the exit sign, hot highlights) is taken to a quarter of the frame's size, blurred
// across and down there, and added back over the frame by the post chain's composite pass
// (composite_pass.hpp), one bilinear tap per pixel:
//   bright pass: four bilinear taps between texels cover the 4x4 block under a quarter-size
//                texel (about, where the size does not divide by 4), each above the
//                threshold keeping its hue;
//   blur: two separable passes, 5 taps (1 4 6 4 1) at ps2.0, 9 taps (binomial, 9 texels
//         wide) at ps3.0, a quarter-size texel (4 pixels) apart.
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
    float resolution = 0.25f; // of the frame's size, where the glow is blurred
    float spacing = 1.0f;    // blur taps this many of its texels apart
};
inline constexpr GlowSettings kGlowSettings{};

bool tierHasGlow(tiers::Tier tier);

class GlowPass : public PostEffect {
public:
    explicit GlowPass(const PostEffectSetup& setup);
    void declare(FrameState& frame, CompositeTerms& terms) override;

private:
    enum Step { Bright, BlurAcross, BlurDown, kSteps };
    // One full-screen step from `source` into `target` (cleared of nothing: every pixel is written).
    graph::ImageRef step(FrameState& frame, Step which, graph::ImageRef source, graph::ImageRef target, glm::vec2 texelStep);

    vk::Context& context_;
    VkFormat colorFormat_;
    FullScreenTriangle triangle_;
    vk::Sampler sampler_;
    vk::SingleSet set_;
    std::array<vk::StoredPipeline, kSteps> pipelines_;
};

} // namespace sw::render
