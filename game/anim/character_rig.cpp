#include "character_rig.hpp"

namespace sw::game {
namespace {

constexpr std::array<std::string_view, kClipCount> kClipNames = {"idle", "run", "jump", "crouch", "fire", "reload"};
constexpr const char* kUpperBodyRoot = "spine";

} // namespace

std::string_view clipName(Clip clip) { return kClipNames[static_cast<size_t>(clip)]; }

bool clipLoops(Clip clip) { return clip == Clip::Idle || clip == Clip::Run || clip == Clip::Crouch; }

CharacterRig::CharacterRig(scene::Scene character, const std::string& sourceName) : scene_(std::move(character)) {
    for (size_t n = 0; n < scene_.nodes.size(); ++n)
        if (scene_.nodes[n].skin >= 0) {
            bodyNode_ = static_cast<int>(n);
            break;
        }
    if (bodyNode_ < 0) throw RigError(sourceName + ": no skinned mesh (a node with both mesh and skin)");
    for (int c = 0; c < kClipCount; ++c) {
        const int index = scene_.findAnimation(kClipNames[static_cast<size_t>(c)]);
        if (index < 0) throw RigError(sourceName + ": no animation named '" + std::string(kClipNames[size_t(c)]) + "'");
        clips_[static_cast<size_t>(c)] = index;
    }
    const int spine = scene_.findNode(kUpperBodyRoot);
    if (spine < 0) throw RigError(sourceName + ": no joint named '" + std::string(kUpperBodyRoot) + "' (the upper body's root)");
    // The upper body: the spine's subtree.
    upperBody_.assign(scene_.nodes.size(), false);
    std::vector<int> pending{spine};
    while (!pending.empty()) {
        const int node = pending.back();
        pending.pop_back();
        upperBody_[static_cast<size_t>(node)] = true;
        for (int child : scene_.nodes[static_cast<size_t>(node)].children) pending.push_back(child);
    }
}

} // namespace sw::game
