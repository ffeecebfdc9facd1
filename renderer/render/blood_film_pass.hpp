#pragma once
// Blood on surfaces: the receivers (materials with extras.blood) are drawn again inside
// the lit pass, after every lighting pass, reading the blood field's display image at
// their atlas UV (blood_atlas.hpp):
//   the stain pass (every tier): the film and the stain as a transmittance multiplied
//     over the lit colour, one texture read: at ps1.1 the whole look, a flat stain;
//   the gloss pass (ps2.0, ps3.0): the wet film's highlight, added, with the normal
//     bent by the film's gradient.
// Both are pulled forward by the additive passes' depth bias and test LESS_OR_EQUAL
// without writing depth. A scene without receivers, or a renderer given no field, has
// no such pass at all.
#include "layouts.hpp"
#include "pipelines.hpp"
#include "shader_library.hpp"
#include "single_set.hpp"

namespace sw::render {

class BloodFilmPass {
public:
    BloodFilmPass(vk::Context& context, ShaderLibrary& shaders, tiers::Tier tier, const SceneLayouts& layouts,
                  const TargetFormats& formats, VkImageView display);

    // Binds the stain pass's pipeline and the blood set; the frame set stays bound.
    void bindStain(VkCommandBuffer cmd) const { bind(cmd, stain_.get()); }
    bool hasGloss() const { return gloss_.get() != VK_NULL_HANDLE; }
    void bindGloss(VkCommandBuffer cmd) const { bind(cmd, gloss_.get()); }

private:
    void bind(VkCommandBuffer cmd, VkPipeline pipeline) const;

    vk::Sampler sampler_;
    vk::SingleSet set_;
    vk::Pipeline stain_, gloss_;
};

} // namespace sw::render
