#include "sim/level.hpp"

#include <glm/geometric.hpp>

namespace sw::game {

std::optional<RayHit> raycastLevel(const Level& level, glm::vec2 origin, glm::vec2 direction, float maxDistance) {
    std::optional<RayHit> nearest;
    float limit = maxDistance;
    for (const Solid& solid : level.solids) {
        if (solid.oneWay) continue;
        if (const auto distance = rayHitDistance(origin, direction, limit, solid.box)) {
            limit = *distance;
            nearest = RayHit{*distance, origin + direction * *distance};
        }
    }
    return nearest;
}

bool lineOfSight(const Level& level, glm::vec2 from, glm::vec2 to) {
    const glm::vec2 offset = to - from;
    const float distance = glm::length(offset);
    if (distance <= 0.0f) return true;
    return !raycastLevel(level, from, offset / distance, distance).has_value();
}

bool groundBelow(const Level& level, glm::vec2 point, float depth) {
    const Aabb probe{{point.x - 0.01f, point.y - depth}, {point.x + 0.01f, point.y}};
    for (const Solid& solid : level.solids)
        if (solid.box.overlaps(probe)) return true;
    return false;
}

} // namespace sw::game
