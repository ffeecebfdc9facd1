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
// Off (the default), none of it exists.
#include "fullscreen.hpp"
#include "resources.hpp"
#include "shader_library.hpp"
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

class GlowPass {
public:
    GlowPass(vk::Context& context, ShaderLibrary& shaders, tiers::Tier tier, VkFormat colorFormat);

    // The image it reads (sampled: the lit target or the edge effect's output) and the
    // frame's size; call again after a resize.
    void setSource(const vk::GpuImage& source, uint32_t width, uint32_t height);
    // Transitions the source from its colour-attachment writes to shader reads, and
    // writes output() (COLOR_ATTACHMENT_OPTIMAL afterwards).
    void record(VkCommandBuffer cmd, const vk::GpuImage& source);
    const vk::GpuImage& output() const { return output_; }

private:
    enum Step { Bright, BlurAcross, BlurDown, Combine, kSteps };
    void step(VkCommandBuffer cmd, Step which, const vk::GpuImage& target, float stepX, float stepY);

    vk::Context& context_;
    VkFormat colorFormat_;
    FullScreenTriangle triangle_;
    vk::Sampler sampler_;
    std::array<vk::SingleSet, kSteps> sets_;
    std::array<vk::Pipeline, kSteps> pipelines_;
    vk::GpuImage half_, halfBlurred_, output_; // half_ holds the bright pass, then the finished blur
};

} // namespace sw::render
