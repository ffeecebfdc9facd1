#pragma once
// The game world as a renderer scene: the level's boxes as static geometry, the player,
// guards and pickups as nodes that move every frame. Until levels come from glTF, this
// is how the simulation's level is drawn.
#include "scene.hpp"
#include "scene_renderer.hpp"
#include "sim/world.hpp"

#include <vector>

namespace sw::game {

struct LevelScene {
    scene::Scene scene;
    int playerNode = -1;
    std::vector<int> enemyNodes; // per world enemy
    std::vector<int> pickupNodes; // per world pickup
};

LevelScene buildLevelScene(const World& world);

// Places the moving nodes at the state `alpha` of the way from the last step's start to
// its end, and points the side camera at the player.
void updateLevelScene(render::SceneRenderer& renderer, const LevelScene& level, const World& world, float alpha);

} // namespace sw::game
