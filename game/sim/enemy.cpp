#include "sim/enemy.hpp"

#include "sim/fixed_step.hpp"
#include "sim/hitscan.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sw::game {
namespace {

constexpr float kArrivalTolerance = 0.15f; // close enough to a patrol end or cover spot

float approach(float value, float target, float maxDelta) {
    if (value < target) return std::min(value + maxDelta, target);
    return std::max(value - maxDelta, target);
}

int signOf(float value) { return value >= 0.0f ? 1 : -1; }

// Guards do not walk off ledges or into walls.
bool pathClear(const Enemy& enemy, const Level& level, int direction, const EnemyTuning& tuning) {
    const float front = enemy.feet.x + static_cast<float>(direction) * (tuning.width * 0.5f + 0.1f);
    if (!groundBelow(level, {front, enemy.feet.y + 0.05f}, 0.4f)) return false;
    const glm::vec2 ahead{enemy.feet.x + static_cast<float>(direction) * 0.1f, enemy.feet.y + 0.05f};
    return !boxBlocked(ahead, tuning.width, tuning.standingHeight - 0.1f, level.solids);
}

void perceive(Enemy& enemy, const Level& level, const EnemyView& view, const EnemyTuning& tuning) {
    const bool tracking = enemy.mode == EnemyMode::Engage;
    enemy.seesPlayer = view.playerAlive && canSee(level, enemy.eye(tuning), enemy.facing, view.playerChest, tracking, tuning);
    if (enemy.seesPlayer) {
        if (enemy.mode == EnemyMode::Patrol) {
            enemy.mode = EnemyMode::Engage;
            enemy.reactionStepsLeft = tuning.reactionSteps;
        }
        enemy.memoryStepsLeft = tuning.memorySteps;
    } else if (enemy.mode == EnemyMode::Engage && (--enemy.memoryStepsLeft <= 0 || !view.playerAlive)) {
        calmEnemy(enemy);
    }
}

// Target horizontal speed while patrolling.
float patrolSpeed(Enemy& enemy, const EnemySpawn& spawn, const Level& level, const EnemyTuning& tuning) {
    enemy.crouching = false;
    if (enemy.patrolWaitStepsLeft > 0) {
        --enemy.patrolWaitStepsLeft;
        return 0.0f;
    }
    const float goal = enemy.patrolDirection > 0 ? spawn.patrolMaxX : spawn.patrolMinX;
    if (std::fabs(goal - enemy.feet.x) <= kArrivalTolerance || !pathClear(enemy, level, enemy.patrolDirection, tuning)) {
        enemy.patrolDirection = -enemy.patrolDirection;
        enemy.patrolWaitStepsLeft = tuning.patrolWaitSteps;
        return 0.0f;
    }
    enemy.facing = enemy.patrolDirection;
    return static_cast<float>(enemy.patrolDirection) * tuning.walkSpeed;
}

// Target horizontal speed while engaged; also decides crouching behind cover.
float engageSpeed(Enemy& enemy, const Level& level, const EnemyView& view, const WeaponTable& weapons,
                  const EnemyTuning& tuning) {
    enemy.facing = signOf(view.playerFeet.x - enemy.feet.x);
    const float healthFraction = static_cast<float>(enemy.health) / static_cast<float>(tuning.maxHealth);
    // Once behind usable cover a guard stays there rather than re-deciding every step.
    const bool keepCover = enemy.tactic == Tactic::TakeCover && enemy.coverIndex >= 0 &&
                           nearestUsableCover(enemy.feet, view.playerFeet, level.coverPoints, tuning) == enemy.coverIndex;
    if (!keepCover) {
        const TacticChoice choice = chooseTactic(enemy.feet, view.playerFeet, weapons[enemy.arsenal.current].range,
                                                 healthFraction, level.coverPoints, tuning);
        enemy.tactic = choice.tactic;
        enemy.coverIndex = choice.coverIndex;
    }

    switch (enemy.tactic) {
    case Tactic::TakeCover: {
        const float goal = level.coverPoints[static_cast<std::size_t>(enemy.coverIndex)].feet.x;
        if (std::fabs(goal - enemy.feet.x) > kArrivalTolerance) {
            enemy.crouching = false;
            const int direction = signOf(goal - enemy.feet.x);
            return pathClear(enemy, level, direction, tuning) ? static_cast<float>(direction) * tuning.chaseSpeed : 0.0f;
        }
        const int cycle = tuning.coverHideSteps + tuning.coverPeekSteps;
        enemy.coverPhaseStep = (enemy.coverPhaseStep + 1) % cycle;
        enemy.crouching = enemy.coverPhaseStep < tuning.coverHideSteps;
        return 0.0f;
    }
    case Tactic::CloseIn: {
        enemy.crouching = false;
        return pathClear(enemy, level, enemy.facing, tuning) ? static_cast<float>(enemy.facing) * tuning.chaseSpeed : 0.0f;
    }
    case Tactic::HoldPosition:
        enemy.crouching = false;
        return 0.0f;
    }
    return 0.0f;
}

EnemyShot tryShoot(Enemy& enemy, const EnemyView& view, const WeaponTable& weapons, const EnemyTuning& tuning, Pcg32& rng) {
    EnemyShot shot;
    Arsenal& arsenal = enemy.arsenal;
    if (arsenal.currentSlot().magazine == 0 || (enemy.crouching && arsenal.currentSlot().magazine < weapons[arsenal.current].magazine)) {
        arsenal.startReload(weapons); // empty, or safely hidden: reload now
        return shot;
    }
    if (enemy.mode != EnemyMode::Engage || !enemy.seesPlayer || enemy.crouching || enemy.reactionStepsLeft > 0) return shot;
    const glm::vec2 muzzle = enemy.eye(tuning);
    const glm::vec2 toTarget = view.playerChest - muzzle;
    const float distance = glm::length(toTarget);
    if (distance > weapons[arsenal.current].range || distance < 1e-4f || !arsenal.fire(weapons)) return shot;
    arsenal.cooldownSteps += tuning.extraFireDelaySteps;
    shot.fired = true;
    shot.muzzle = muzzle;
    shot.aim = deviate(toTarget / distance, tuning.aimErrorDegrees * (std::numbers::pi_v<float> / 180.0f), rng);
    return shot;
}

} // namespace

Enemy spawnEnemy(const EnemySpawn& spawn, const WeaponTable& weapons, const EnemyTuning& tuning) {
    Enemy enemy;
    enemy.feet = spawn.feet;
    enemy.previousFeet = spawn.feet;
    enemy.health = tuning.maxHealth;
    enemy.arsenal.infiniteReserve = true; // what a guard drops is set by the level, not by what he fired
    enemy.arsenal.current = spawn.weapon;
    enemy.arsenal.give(spawn.weapon, weapons);
    // Sets off towards the farther patrol end, so a guard placed at one end walks the route.
    enemy.patrolDirection = spawn.patrolMaxX - spawn.feet.x >= spawn.feet.x - spawn.patrolMinX ? 1 : -1;
    enemy.facing = enemy.patrolDirection;
    return enemy;
}

EnemyShot stepEnemy(Enemy& enemy, const EnemySpawn& spawn, const Level& level, const EnemyView& view,
                    const WeaponTable& weapons, const EnemyTuning& tuning, Pcg32& rng) {
    enemy.previousFeet = enemy.feet;
    if (!enemy.alive()) return {};
    enemy.arsenal.advance(weapons);
    // Counted down before perceiving, so the step of noticing is not a reaction step.
    if (enemy.reactionStepsLeft > 0) --enemy.reactionStepsLeft;
    perceive(enemy, level, view, tuning);

    float targetSpeed = 0.0f;
    EnemyShot shot;
    if (enemy.hitStunStepsLeft > 0) {
        --enemy.hitStunStepsLeft; // staggered: keeps its knockback, does nothing else
        targetSpeed = enemy.velocity.x;
    } else {
        targetSpeed = enemy.mode == EnemyMode::Engage ? engageSpeed(enemy, level, view, weapons, tuning)
                                                      : patrolSpeed(enemy, spawn, level, tuning);
        shot = tryShoot(enemy, view, weapons, tuning, rng);
    }

    enemy.velocity.x = approach(enemy.velocity.x, targetSpeed, tuning.acceleration * kStepSeconds);
    enemy.velocity.y = std::max(enemy.velocity.y - tuning.gravity * kStepSeconds, -tuning.maxFallSpeed);
    const MoveResult moved = moveBox(enemy.feet, tuning.width, enemy.height(tuning), enemy.velocity * kStepSeconds, level.solids);
    enemy.feet = moved.feet;
    if (moved.hitWall) enemy.velocity.x = 0.0f;
    if (moved.hitFloor || moved.hitCeiling) enemy.velocity.y = 0.0f;
    enemy.grounded = moved.hitFloor;
    return shot;
}

bool hitEnemy(Enemy& enemy, int damage, glm::vec2 shotDirection, const EnemyTuning& tuning) {
    if (!enemy.alive()) return false;
    enemy.health -= damage;
    if (enemy.health <= 0) {
        enemy.health = 0;
        enemy.mode = EnemyMode::Dead;
        enemy.velocity = {0.0f, 0.0f};
        return true;
    }
    enemy.hitStunStepsLeft = tuning.hitStunSteps;
    enemy.velocity.x = shotDirection.x >= 0.0f ? tuning.hitKnockbackSpeed : -tuning.hitKnockbackSpeed;
    enemy.facing = shotDirection.x >= 0.0f ? -1 : 1; // face where the shot came from
    if (enemy.mode == EnemyMode::Patrol) {
        enemy.mode = EnemyMode::Engage;
        enemy.reactionStepsLeft = tuning.reactionSteps;
    }
    enemy.memoryStepsLeft = tuning.memorySteps;
    return false;
}

void calmEnemy(Enemy& enemy) {
    if (!enemy.alive()) return;
    enemy.mode = EnemyMode::Patrol;
    enemy.tactic = Tactic::HoldPosition;
    enemy.coverIndex = -1;
    enemy.memoryStepsLeft = 0;
    enemy.reactionStepsLeft = 0;
    enemy.crouching = false;
}

} // namespace sw::game
