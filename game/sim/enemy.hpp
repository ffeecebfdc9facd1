#pragma once
// A guard: patrols, notices the player, takes cover or closes in, shoots, staggers
// when hit. The decisions are enemy_ai's; this file turns them into movement and shots.
#include "sim/arsenal.hpp"
#include "sim/enemy_ai.hpp"
#include "sim/level.hpp"
#include "sim/rng.hpp"
#include "sim/tuning.hpp"

#include <glm/vec2.hpp>

namespace sw::game {

enum class EnemyMode : int { Patrol = 0, Engage = 1, Dead = 2 };

struct Enemy {
    glm::vec2 feet{0.0f};
    glm::vec2 previousFeet{0.0f};
    glm::vec2 velocity{0.0f};
    bool grounded = false;
    bool crouching = false;
    int facing = 1;
    int health = 100;
    Arsenal arsenal;

    EnemyMode mode = EnemyMode::Patrol;
    Tactic tactic = Tactic::HoldPosition;
    int coverIndex = -1;
    bool seesPlayer = false;
    int patrolDirection = 1;
    int patrolWaitStepsLeft = 0;
    int reactionStepsLeft = 0;  // until the first shot after noticing
    int memoryStepsLeft = 0;    // engaged without sight until this runs out
    int hitStunStepsLeft = 0;
    int coverPhaseStep = 0;     // position in the hide/peek cycle

    bool alive() const { return mode != EnemyMode::Dead; }
    float height(const EnemyTuning& tuning) const { return crouching ? tuning.crouchingHeight : tuning.standingHeight; }
    Aabb box(const EnemyTuning& tuning) const { return Aabb::fromFeet(feet, tuning.width, height(tuning)); }
    glm::vec2 eye(const EnemyTuning& tuning) const { return feet + glm::vec2(0.0f, height(tuning) * tuning.eyeHeightFraction); }
};

Enemy spawnEnemy(const EnemySpawn& spawn, const WeaponTable& weapons, const EnemyTuning& tuning);

// What the enemy can know about the player this step.
struct EnemyView {
    glm::vec2 playerFeet{0.0f};
    glm::vec2 playerChest{0.0f};
    bool playerAlive = false;
};

// A shot the enemy has already paid for (the round is spent); the world traces it.
struct EnemyShot {
    bool fired = false;
    glm::vec2 muzzle{0.0f};
    glm::vec2 aim{1.0f, 0.0f}; // already includes the guard's aim error
};

EnemyShot stepEnemy(Enemy& enemy, const EnemySpawn& spawn, const Level& level, const EnemyView& view,
                    const WeaponTable& weapons, const EnemyTuning& tuning, Pcg32& rng);

// Damage, stagger, knockback, and alertness: a guard shot from behind turns round.
// Returns true when this hit killed it.
bool hitEnemy(Enemy& enemy, int damage, glm::vec2 shotDirection, const EnemyTuning& tuning);

// After the player respawns, guards forget him and go back to patrolling.
void calmEnemy(Enemy& enemy);

} // namespace sw::game
