#pragma once
// The game world as a renderer scene: the level's own glTF scene (or, for the built-in
// test level, its boxes), the player and guards as copies of their skinned models, and
// the pickups as nodes that move every frame.
#include "character_presenter.hpp"
#include "playable_level.hpp"
#include "scene.hpp"
#include "render_world.hpp"
#include "sim/world.hpp"

#include <vector>

namespace sw::game {

struct LevelScene {
    scene::Scene scene;
    CharacterNodes player;
    std::vector<CharacterNodes> enemies; // per world enemy
    std::vector<int> pickupNodes; // per world pickup
    std::vector<CameraZone> cameraZones;
};

LevelScene buildLevelScene(const World& world, const PlayableLevel& level, const CharacterRigs& rigs);

// Places the pickups at the state `alpha` of the way from the last step's start to its
// end (a taken one hidden), and points the side camera at the player (CharacterPresenter
// poses the characters).
void updateLevelScene(render::RenderWorld& view, const LevelScene& level, const World& world, float alpha);

} // namespace sw::game
