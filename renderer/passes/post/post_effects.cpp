#include "post_effect.hpp"
#include "post_effect_names.hpp"

#include "edge_pass.hpp"
#include "glow_pass.hpp"
#include "grade_pass.hpp"

#include <algorithm>
#include <array>

namespace sw::render {
namespace {

bool everyTier(tiers::Tier) { return true; }

template <typename Effect> std::unique_ptr<PostEffect> make(const PostEffectSetup& setup) {
    return std::make_unique<Effect>(setup);
}

// The post effects, in the order they apply: one line each, agreeing with the names that
// the settings file reads (post_effect_names.hpp), as checked below.
constexpr std::array kPostEffects{
    PostEffectKind{"edges", "darken the edges: a post effect through render-to-texture, per tier", "", everyTier,
                   make<EdgePass>},
    PostEffectKind{"glow", "make what is bright glow: a post effect through render-to-texture (ps2.0 and ps3.0)", "",
                   tierHasGlow, make<GlowPass>},
    PostEffectKind{"grade", "colour-grade the frame through a .cube table (Resolve, Photoshop, OCIO): 3D at ps2.0 "
                   "and ps3.0, per-channel curves at ps1.1", "FILE", everyTier, make<GradePass>},
};

constexpr bool agreesWithTheNames() {
    if (kPostEffects.size() != kPostEffectNames.size()) return false;
    for (std::size_t i = 0; i < kPostEffects.size(); ++i) {
        const PostEffectKind& kind = kPostEffects[i];
        if (kind.name != kPostEffectNames[i].name || kPostEffectNames[i].takesFile == kind.argument.empty())
            return false;
    }
    return true;
}
// Every row gives its functions (the array's size follows its rows); a function pointer's
// null test is not a constant expression under the sanitizers, so it is not checked here.
static_assert(agreesWithTheNames(), "post_effect_names.hpp and this table disagree on a name, its place or its file");

} // namespace

std::span<const PostEffectKind> postEffectKinds() { return kPostEffects; }

std::vector<std::string> stepSwitchedPostEffects(const std::vector<std::string>& on, int direction) {
    std::vector<std::string> names;
    for (const PostEffectKind& kind : kPostEffects)
        if (kind.argument.empty()) names.emplace_back(kind.name);
    uint32_t bits = 0;
    for (size_t i = 0; i < names.size(); ++i)
        if (std::find(on.begin(), on.end(), names[i]) != on.end()) bits |= 1u << i;
    const uint32_t count = 1u << names.size();
    bits = (bits + count + static_cast<uint32_t>(direction % static_cast<int>(count) + static_cast<int>(count))) % count;
    std::vector<std::string> next;
    for (size_t i = 0; i < names.size(); ++i)
        if (bits & (1u << i)) next.push_back(names[i]);
    return next;
}

const PostEffectKind* findPostEffect(std::string_view name) {
    for (const PostEffectKind& kind : kPostEffects)
        if (kind.name == name) return &kind;
    return nullptr;
}

} // namespace sw::render
