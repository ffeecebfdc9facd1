#include "post_effect.hpp"

#include "edge_pass.hpp"
#include "glow_pass.hpp"

#include <array>

namespace sw::render {
namespace {

bool everyTier(tiers::Tier) { return true; }

template <typename Effect> std::unique_ptr<PostEffect> make(const PostEffectSetup& setup) {
    return std::make_unique<Effect>(setup);
}

// The post effects, in the order they apply: one line each.
const std::array<PostEffectKind, 2> kPostEffects{{
    {"edges", "darken the edges: a post effect through render-to-texture, per tier", "", everyTier, make<EdgePass>},
    {"glow", "make what is bright glow: a post effect through render-to-texture (ps2.0 and ps3.0)", "", tierHasGlow,
     make<GlowPass>},
}};

} // namespace

std::span<const PostEffectKind> postEffectKinds() { return kPostEffects; }

const PostEffectKind* findPostEffect(std::string_view name) {
    for (const PostEffectKind& kind : kPostEffects)
        if (kind.name == name) return &kind;
    return nullptr;
}

} // namespace sw::render
