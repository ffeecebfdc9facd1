#pragma once
// Loading a Sweet Water level from glTF 2.0 (format: docs/level-format.md). The game's
// rules see only the sw::game::Level inside; the camera zones and particle emitters are
// for the renderer, and the loaded Scene is kept so the renderer does not read the file twice.
#include "sim/aabb.hpp"
#include "sim/level.hpp"

#include <scene.hpp>

#include <glm/vec3.hpp>

#include <stdexcept>
#include <string>
#include <vector>

namespace sw::game {

// The message names the file, the node and the problem, e.g.
// "prison_ship.gltf: node 'guard_2' (nodes[14]): weapon 'laser' is not one of pistol, shotgun, smg, rifle".
class LevelFileError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// A room's camera framing: while the player is inside `box`, the camera uses `zoom`
// (1 = the default framing, 2 = twice as close).
struct CameraZone {
    std::string name;
    Aabb box;
    float zoom = 1.0f;
};

// A particle effect that runs for the whole level (fire, sparks, steam): the renderer's
// particle systems look up `effect` by name.
struct ParticleEmitter {
    std::string name;
    std::string effect;
    glm::vec3 position{0.0f};
    float particlesPerSecond = 0.0f;
};

struct LoadedLevel {
    Level level;                          // id: the file name without extension
    std::vector<CameraZone> cameraZones;  // in node-name order
    std::vector<ParticleEmitter> emitters;
    scene::Scene scene;                   // geometry, materials, lights as loaded
};

// Throws LevelFileError (also for files sw::scene::loadGltf rejects).
LoadedLevel loadLevel(const std::string& gltfPath);

// The zone for a point: the smallest zone that contains it (so a small zone inside a big
// room wins), nullptr outside every zone.
const CameraZone* cameraZoneAt(const std::vector<CameraZone>& zones, glm::vec2 point);

} // namespace sw::game
