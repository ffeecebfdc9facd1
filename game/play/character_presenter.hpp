#pragma once
// The player and the guards as skinned, animated characters: each world character gets
// a copy of its model in the level scene, an animator fed from its state and its
// events, and a pose handed to the renderer every frame.
#include "anim/character_animator.hpp"
#include "render_world.hpp"
#include "sim/world.hpp"

#include <memory>

namespace sw::game {

struct CharacterRigs {
    CharacterRig prisoner; // the player
    CharacterRig guard;
};

// assets/characters/prisoner.gltf and guard.gltf; throws naming the file.
CharacterRigs loadCharacterRigs();

// Where one character's copy sits in the level scene.
struct CharacterNodes {
    int nodeOffset = 0; // rig node i is scene node nodeOffset + i
    int body = -1;      // the skinned node, in scene indices
};

// What the animator should show for a character's state this step.
AnimationIntent intentFor(bool grounded, bool crouching, float speedX, bool reloading, bool firedRecently);

class CharacterPresenter {
public:
    CharacterPresenter(const CharacterRigs& rigs, const CharacterNodes& player, std::vector<CharacterNodes> enemies);

    // Once per simulation step: shots and reloads start the upper-body clips.
    void observeStep(const World& world);
    // Once per frame: `seconds` of animation time, characters placed `alpha` of the way
    // through the last step.
    void present(render::RenderWorld& view, const World& world, float alpha, float seconds);

private:
    struct Animated {
        const CharacterRig* rig;
        CharacterNodes nodes;
        CharacterAnimator animator;
        int stepsSinceShot = 1 << 20;
        bool actionStarted = false;
    };
    void pose(render::RenderWorld& view, Animated& character, const AnimationIntent& intent, const glm::mat4& root,
              float seconds);
    std::unique_ptr<Animated> player_;
    std::vector<std::unique_ptr<Animated>> enemies_;
};

} // namespace sw::game
