#pragma once
// Enemy decisions as pure functions of what the enemy knows, so tests can pose a
// situation and check the choice without running a world.
#include "sim/level.hpp"
#include "sim/tuning.hpp"

#include <glm/vec2.hpp>

#include <span>

namespace sw::game {

// Within view range, inside the view cone around facing (skipped when the enemy is
// already tracking the target) and not hidden behind a solid.
bool canSee(const Level& level, glm::vec2 eye, int facing, glm::vec2 target, bool alreadyTracking, const EnemyTuning& tuning);

enum class Tactic : int { CloseIn = 0, TakeCover = 1, HoldPosition = 2 };

struct TacticChoice {
    Tactic tactic = Tactic::HoldPosition;
    int coverIndex = -1; // into the cover list, for TakeCover
};

// The nearest cover on the enemy's floor, within the search radius, that shields from
// the target's side; -1 if none.
int nearestUsableCover(glm::vec2 enemyFeet, glm::vec2 targetFeet, std::span<const CoverPoint> cover, const EnemyTuning& tuning);

// 1. Usable cover and (within preferred range, or badly hurt): take cover.
// 2. Otherwise, farther than the preferred range (a part of the weapon's range): close in.
// 3. Otherwise hold position and shoot.
// A shotgun guard thus rushes, a rifle guard takes cover and snipes.
TacticChoice chooseTactic(glm::vec2 enemyFeet, glm::vec2 targetFeet, float weaponRange, float healthFraction,
                          std::span<const CoverPoint> cover, const EnemyTuning& tuning);

} // namespace sw::game
