#pragma once
// The edge post effect: the frame with its edges darkened, folded into the post chain's
// full-resolution pass (composite_pass.hpp, shaders/post_composite.frag). Each tier finds
// edges as its budget allows:
//   ps1.1: a Roberts cross of 4 colour taps (the offsets come from the vertex: a ps1.1
//          pixel reads textures at interpolants only);
//   ps2.0: Sobel on luminance, 8 unfiltered taps of the frame's bytes at computed offsets;
//   ps3.0: the same, and depth edges: the depth's Laplacian relative to 1/z, which is
//          zero on any plane and large at silhouettes and creases.
#include "post_effect.hpp"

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

class EdgePass : public PostEffect {
public:
    explicit EdgePass(const PostEffectSetup& setup) : tier_(setup.tier) {}
    void declare(FrameState&, CompositeTerms& terms) override { terms.edges = true; }
    bool readsRawColour() const override { return tier_ != tiers::Tier::PS11; } // ps1.1's taps are its colour

private:
    tiers::Tier tier_;
};

} // namespace sw::render
