#include "sim/enemy_ai.hpp"

#include <glm/geometric.hpp>

#include <cmath>
#include <numbers>

namespace sw::game {

bool canSee(const Level& level, glm::vec2 eye, int facing, glm::vec2 target, bool alreadyTracking, const EnemyTuning& tuning) {
    const glm::vec2 offset = target - eye;
    const float distance = glm::length(offset);
    if (distance > tuning.viewRange) return false;
    if (!alreadyTracking && distance > 1e-4f) {
        const float cosine = offset.x * static_cast<float>(facing) / distance;
        const float halfAngle = tuning.viewHalfAngleDegrees * (std::numbers::pi_v<float> / 180.0f);
        if (cosine < std::cos(halfAngle)) return false;
    }
    return lineOfSight(level, eye, target);
}

int nearestUsableCover(glm::vec2 enemyFeet, glm::vec2 targetFeet, std::span<const CoverPoint> cover, const EnemyTuning& tuning) {
    constexpr float kSameFloorTolerance = 0.5f; // enemies walk; they do not climb to cover
    int best = -1;
    float bestDistance = tuning.coverSearchRadius;
    for (std::size_t i = 0; i < cover.size(); ++i) {
        const CoverPoint& point = cover[i];
        if (std::fabs(point.feet.y - enemyFeet.y) > kSameFloorTolerance) continue;
        const float side = targetFeet.x - point.feet.x;
        if (side * static_cast<float>(point.shieldsFrom) <= 0.0f) continue; // the wall faces the other way
        const float distance = std::fabs(point.feet.x - enemyFeet.x);
        if (distance <= bestDistance) {
            bestDistance = distance;
            best = static_cast<int>(i);
        }
    }
    return best;
}

TacticChoice chooseTactic(glm::vec2 enemyFeet, glm::vec2 targetFeet, float weaponRange, float healthFraction,
                          std::span<const CoverPoint> cover, const EnemyTuning& tuning) {
    const float distance = glm::length(targetFeet - enemyFeet);
    const bool inPreferredRange = distance <= weaponRange * tuning.preferredRangeFraction;
    const bool badlyHurt = healthFraction < tuning.coverHealthFraction;
    const int coverIndex = nearestUsableCover(enemyFeet, targetFeet, cover, tuning);
    if (coverIndex >= 0 && (inPreferredRange || badlyHurt)) return {Tactic::TakeCover, coverIndex};
    if (!inPreferredRange) return {Tactic::CloseIn, -1};
    return {Tactic::HoldPosition, -1};
}

} // namespace sw::game
