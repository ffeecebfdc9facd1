#pragma once
// A level, for now: static boxes in the vertical x-y plane and the entities placed on
// them. (The glTF level of issue 5 item 2 will be converted into this.)
#include "sim/aabb.hpp"
#include "sim/collision.hpp"
#include "sim/weapon_table.hpp"

#include <glm/vec2.hpp>

#include <optional>
#include <string>
#include <vector>

namespace sw::game {

struct EnemySpawn {
    glm::vec2 feet{0.0f};
    WeaponId weapon = WeaponId::Pistol;
    float patrolMinX = 0.0f; // walks between these two x positions
    float patrolMaxX = 0.0f;
    int dropAmmo = 0;        // rounds of its weapon it drops on death
};

enum class PickupKind : int { Ammo = 0, Weapon = 1 };

struct PickupSpawn {
    glm::vec2 position{0.0f}; // centre
    PickupKind kind = PickupKind::Ammo;
    WeaponId weapon = WeaponId::Pistol;
    int rounds = 0;
};

struct Checkpoint {
    Aabb trigger;         // touching it makes it the respawn point
    glm::vec2 respawnFeet{0.0f};
};

// A spot behind a low wall; it shields from shots coming from one side only.
struct CoverPoint {
    glm::vec2 feet{0.0f};
    int shieldsFrom = 1; // +1: from the right (+x), -1: from the left
};

struct Level {
    std::string id;
    std::vector<Solid> solids;
    glm::vec2 playerSpawn{0.0f};
    std::vector<Checkpoint> checkpoints;
    Aabb exit;
    std::vector<EnemySpawn> enemies;
    std::vector<PickupSpawn> pickups;
    std::vector<CoverPoint> coverPoints;
    float killPlaneY = -50.0f;          // falling below it kills
};

struct RayHit {
    float distance = 0.0f;
    glm::vec2 point{0.0f};
};

// The nearest solid (one-way platforms excluded: shots and sight pass through them)
// along a unit direction, within maxDistance.
std::optional<RayHit> raycastLevel(const Level& level, glm::vec2 origin, glm::vec2 direction, float maxDistance);

// No solid between the two points.
bool lineOfSight(const Level& level, glm::vec2 from, glm::vec2 to);

// Something to stand on just below this point (one-way platforms count).
bool groundBelow(const Level& level, glm::vec2 point, float depth);

} // namespace sw::game
