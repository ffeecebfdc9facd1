#pragma once
// The edge post effect, through render-to-texture: after the lit pass the scene's colour
// (and at ps3.0 its depth) is read as textures and the frame is written again with its
// edges darkened. Each tier finds edges as its budget allows:
//   ps1.1: a Roberts cross of 4 colour taps (the offsets come from the vertex: a ps1.1
//          pixel reads textures at interpolants only);
//   ps2.0: Sobel on luminance, 8 taps at computed offsets;
//   ps3.0: the same, and depth edges: the depth's Laplacian relative to 1/z, which is
//          zero on any plane and large at silhouettes and creases.
// Off (the default), none of it exists and the pass costs nothing.
#include "barrier.hpp"
#include "fullscreen.hpp"
#include "resources.hpp"
#include "shader_library.hpp"
#include "single_set.hpp"

namespace sw::render {

// The one table of the effect's strengths.
struct EdgeStrengths {
    // Colour edges: (squared difference - threshold) * strength, the difference of two
    // neighbouring colours at ps1.1, the luminance gradient / 4 (Sobel) at ps2.0+.
    float colour = 8.0f;
    float colourThreshold = 0.02f; // below it texture detail stays untouched
    float depth = 40.0f;           // ps3.0: the relative depth Laplacian, times this
};
inline constexpr EdgeStrengths kEdgeStrengths{};

class EdgePass {
public:
    EdgePass(vk::Context& context, ShaderLibrary& shaders, tiers::Tier tier, VkFormat colorFormat);

    // The images it reads (SAMPLED) and the size it writes; call again after a resize.
    void setSources(const vk::GpuImage& color, const vk::GpuImage& depth, uint32_t width, uint32_t height);
    // Transitions the sources from their lit-pass writes (the depth from `depthBefore`, its
    // last use) to shader reads, and writes output() (COLOR_ATTACHMENT_OPTIMAL afterwards).
    void record(VkCommandBuffer cmd, const vk::GpuImage& color, const vk::GpuImage& depth,
                const vk::ImageState& depthBefore);
    const vk::GpuImage& output() const { return output_; }

private:
    vk::Context& context_;
    VkFormat colorFormat_;
    FullScreenTriangle triangle_;
    uint32_t width_ = 0, height_ = 0;
    vk::GpuImage output_;
    vk::Sampler sampler_;
    vk::SingleSet set_;
    vk::Pipeline pipeline_;
};

} // namespace sw::render
