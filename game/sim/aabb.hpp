#pragma once
// Axis-aligned boxes in the level's vertical x-y plane (x right, y up, metres).
#include <glm/vec2.hpp>

#include <optional>

namespace sw::game {

struct Aabb {
    glm::vec2 min{0.0f};
    glm::vec2 max{0.0f};

    static Aabb fromFeet(glm::vec2 feet, float width, float height) {
        return {{feet.x - width * 0.5f, feet.y}, {feet.x + width * 0.5f, feet.y + height}};
    }
    glm::vec2 center() const { return (min + max) * 0.5f; }
    // Touching edges do not overlap: a character standing on a floor is not inside it.
    bool overlaps(const Aabb& other) const {
        return min.x < other.max.x && max.x > other.min.x && min.y < other.max.y && max.y > other.min.y;
    }
    bool contains(glm::vec2 point) const {
        return point.x >= min.x && point.x <= max.x && point.y >= min.y && point.y <= max.y;
    }
};

// Distance along a unit direction at which the ray enters the box, if it does within
// maxDistance. A ray that starts inside hits at 0.
std::optional<float> rayHitDistance(glm::vec2 origin, glm::vec2 direction, float maxDistance, const Aabb& box);

} // namespace sw::game
