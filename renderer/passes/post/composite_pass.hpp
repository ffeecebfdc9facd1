#pragma once
// The post chain's one full-resolution pass: the effects' terms (post_effect.hpp) folded
// into one read of the frame and one write (shaders/post_composite.frag), so the frame
// pays one full-screen pass for all of them; what an effect needs at a lower resolution
// (the glow's blur) it declares itself. ps1.1's 4 reads and 8 slots hold one term: there
// the terms run a pass each, in order. Every read that needs no filtering is unfiltered,
// and the edge taps read the frame's bytes without their sRGB decode.
#include "fullscreen.hpp"
#include "post_effect.hpp"
#include "single_set.hpp"

#include <map>

namespace sw::render {

class CompositePass {
public:
    CompositePass(vk::Context& context, ShaderLibrary& shaders, tiers::Tier tier, VkFormat colorFormat,
                  uint32_t framesInFlight);

    // Reads frame.color (the scene's, made with a raw view: lit_pass.cpp) and what the
    // terms name; sets frame.color to the result. Nothing when no term is asked for.
    void declare(FrameState& frame, const CompositeTerms& terms);

private:
    // A variant: which terms it folds in (bit 0 edges, 1 glow, 2 grade).
    using Variant = uint32_t;
    const vk::StoredPipeline& pipeline(Variant variant);
    void declarePass(FrameState& frame, const CompositeTerms& terms, Variant variant, uint32_t index);

    vk::Context& context_;
    ShaderLibrary& shaders_;
    tiers::Tier tier_;
    VkFormat colorFormat_;
    FullScreenTriangle triangle_;
    vk::Sampler nearest_, linear_;
    vk::SingleSet set_;
    std::map<Variant, vk::StoredPipeline> pipelines_; // made the first time a frame asks for one
};

} // namespace sw::render
