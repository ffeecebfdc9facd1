#pragma once
// A character model as the animator needs it: its skinned body, the clips by name, and
// which nodes belong to the upper body (the layer that fires and reloads over the legs).
// The names are the ones tools/characters/make_characters.py writes (docs/characters.md).
#include "scene.hpp"

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace sw::game {

enum class Clip : int { Idle, Run, Jump, Crouch, Fire, Reload };
inline constexpr int kClipCount = 6;
std::string_view clipName(Clip clip); // "idle", "run", ...

// Looping clips repeat; the others hold their last key.
bool clipLoops(Clip clip);

class RigError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class CharacterRig {
public:
    // Throws RigError naming the file and what is missing.
    CharacterRig(scene::Scene character, const std::string& sourceName);

    const scene::Scene& scene() const { return scene_; }
    int bodyNode() const { return bodyNode_; } // the node with the skinned mesh
    const scene::Skin& skin() const { return scene_.skins[static_cast<size_t>(scene_.nodes[size_t(bodyNode_)].skin)]; }
    const scene::Animation& animation(Clip clip) const {
        return scene_.animations[static_cast<size_t>(clips_[static_cast<size_t>(clip)])];
    }
    // Upper body: the spine and everything above it (chest, head, arms, the gun).
    bool upperBody(int node) const { return upperBody_.at(static_cast<size_t>(node)); }

private:
    scene::Scene scene_;
    int bodyNode_ = -1;
    std::array<int, kClipCount> clips_{};
    std::vector<bool> upperBody_;
};

} // namespace sw::game
