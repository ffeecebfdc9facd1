#pragma once
// A post effect: what it needs at the resolution it needs (the glow's quarter-size
// chain), declared as passes that read the finished scene (frame.color, frame.depth), and
// what it folds into the chain's one full-resolution pass (composite_pass.hpp). The
// effects a renderer runs are data: a list of choices (RenderSettings::post) looked up in
// one table of kinds (post_effects.cpp), applied in the table's order. Adding one is its
// pass file, its term in the composite shader, one line in that table, and its test.
#include "frame_state.hpp"
#include "shader_library.hpp"

#include <array>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace sw::render {

struct PostEffectSetup {
    vk::Context& context;
    ShaderLibrary& shaders;
    tiers::Tier tier;
    VkFormat colorFormat;
    uint32_t framesInFlight;
    std::string argument; // what the effect's flag was given (a file), or empty
};

// What the effects fold into the composite pass, each term applied in this order.
struct CompositeTerms {
    bool edges = false;                  // darken the edges (edge_pass.hpp)
    std::optional<graph::ImageRef> glow; // add this blurred glow (glow_pass.hpp)
    struct Grade {
        VkImageView table = VK_NULL_HANDLE; // ps2.0, ps3.0: the 3D table
        glm::vec4 lutScaleOffset{0.0f};
        std::array<glm::vec4, 3> curves{}; // ps1.1: each channel's quadratic Bezier
    };
    std::optional<Grade> grade; // grade the colours (grade_pass.hpp)
};

class PostEffect {
public:
    virtual ~PostEffect() = default;
    // Declares the effect's own passes (reading frame.color as the scene left it) and adds
    // its term to `terms`.
    virtual void declare(FrameState& frame, CompositeTerms& terms) = 0;
    // Whether its term reads the scene colour's raw view (the lit pass then makes one).
    virtual bool readsRawColour() const { return false; }
};

struct PostEffectKind {
    std::string_view name;     // the command-line flag is --name
    std::string_view help;
    std::string_view argument; // what the flag takes ("FILE"); empty: a plain switch
    bool (*availableAt)(tiers::Tier);
    std::unique_ptr<PostEffect> (*create)(const PostEffectSetup& setup);
};

// Every post effect, in the order they apply.
std::span<const PostEffectKind> postEffectKinds();
const PostEffectKind* findPostEffect(std::string_view name);
// The plain switches (effects without a file) as a set a menu steps through: the 2^n
// sets in counting order (none, the first, the second, both, ...), `direction` steps on.
std::vector<std::string> stepSwitchedPostEffects(const std::vector<std::string>& on, int direction);

// One effect a renderer is asked to run.
struct PostEffectChoice {
    std::string name;
    std::string argument;
    bool operator==(const PostEffectChoice&) const = default;
};

} // namespace sw::render
