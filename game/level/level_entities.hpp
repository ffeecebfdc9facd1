#pragma once
// Turns the level nodes of a glTF scene (those whose extras hold "collision" or "entity")
// into a LoadedLevel, one node at a time, then checks the whole (one spawn, one exit...).
#include "level/node_extras.hpp"

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace sw::game::level_detail {

class LevelAssembler {
public:
    explicit LevelAssembler(std::string file) : file_(std::move(file)) {}

    // Ignores nodes with no level keys in their extras (other tools may add their own).
    void addNode(const scene::Node& node, int nodeIndex);
    // Sorts every list by node name and checks what the level as a whole needs.
    LoadedLevel finish(std::string levelId);

private:
    void addCollision(const NodeExtras& extras);
    void addEntity(const NodeExtras& extras);

    template <typename T>
    using Named = std::vector<std::pair<std::string, T>>;

    std::string file_;
    std::map<std::string, int> nodeByName_; // names must be unique: lists are ordered by them
    Named<Solid> solids_;
    Named<glm::vec2> spawns_;
    Named<Checkpoint> checkpoints_;
    Named<Aabb> exits_;
    Named<EnemySpawn> enemies_;
    Named<PickupSpawn> pickups_;
    Named<CoverPoint> cover_;
    Named<CameraZone> cameraZones_;
    Named<ParticleEmitter> emitters_;
    Named<float> killPlanes_;
};

} // namespace sw::game::level_detail
