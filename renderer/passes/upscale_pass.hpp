#pragma once
// --render-scale's last step: the 3D frame, rendered and post-processed at the scale times
// the output's size, brought to the output's size before the HUD is drawn over it
// (shaders/post_upscale.frag): bilinear at ps1.1, Catmull-Rom (sharper) above.
#include "frame_state.hpp"
#include "fullscreen.hpp"
#include "shader_library.hpp"
#include "single_set.hpp"

namespace sw::render {

class UpscalePass {
public:
    UpscalePass(vk::Context& context, ShaderLibrary& shaders, tiers::Tier tier, VkFormat colorFormat,
                uint32_t framesInFlight);

    // Reads frame.color and sets it to an image of the output's size.
    void declare(FrameState& frame);

private:
    vk::Context& context_;
    VkFormat colorFormat_;
    FullScreenTriangle triangle_;
    vk::Sampler sampler_;
    vk::SingleSet set_;
    vk::StoredPipeline pipeline_;
};

} // namespace sw::render
