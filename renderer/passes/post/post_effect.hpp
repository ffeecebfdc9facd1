#pragma once
// A post effect: passes that read the finished scene (frame.color, frame.depth) and leave
// frame.color as their output. The effects a renderer runs are data: a list of choices
// (RenderSettings::post) looked up in one table of kinds (post_effects.cpp), applied in
// the table's order. Adding one is its pass file, its shaders, one line in that table,
// and its test.
#include "frame_state.hpp"
#include "shader_library.hpp"

#include <memory>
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

class PostEffect {
public:
    virtual ~PostEffect() = default;
    virtual void declare(FrameState& frame) = 0;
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
