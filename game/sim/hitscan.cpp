#include "sim/hitscan.hpp"

#include <cmath>

namespace sw::game {

glm::vec2 rotated(glm::vec2 direction, float radians) {
    const float c = std::cos(radians);
    const float s = std::sin(radians);
    return {direction.x * c - direction.y * s, direction.x * s + direction.y * c};
}

glm::vec2 deviate(glm::vec2 aim, float spreadRadians, Pcg32& rng) {
    return rotated(aim, rng.nextSigned() * spreadRadians);
}

PelletResult tracePellet(const Level& level, glm::vec2 origin, glm::vec2 direction, float range, std::span<const Aabb> targets) {
    PelletResult result;
    result.direction = direction;
    result.distance = range;
    if (const auto wall = raycastLevel(level, origin, direction, range)) {
        result.distance = wall->distance;
        result.hitLevel = true;
    }
    for (std::size_t i = 0; i < targets.size(); ++i) {
        if (targets[i].min == targets[i].max) continue;
        // Limited to the wall's distance: a target level with the wall's face still counts.
        const auto distance = rayHitDistance(origin, direction, result.distance, targets[i]);
        if (!distance) continue;
        if (result.target >= 0 && *distance >= result.distance) continue; // an earlier target is nearer
        result.distance = *distance;
        result.target = static_cast<int>(i);
        result.hitLevel = false;
    }
    result.end = origin + direction * result.distance;
    return result;
}

} // namespace sw::game
