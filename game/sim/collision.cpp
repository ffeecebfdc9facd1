#include "sim/collision.hpp"

#include <algorithm>

namespace sw::game {
namespace {

// Faces closer than this count as touching: float rounding may leave a box a hair
// inside the face it stopped at, and the next sweep must still treat that face as ahead.
constexpr float kContactSlop = 1e-4f;

bool rangesOverlap(float aMin, float aMax, float bMin, float bMax) {
    return aMin < bMax - kContactSlop && aMax > bMin + kContactSlop;
}

} // namespace

MoveResult moveBox(glm::vec2 feet, float width, float height, glm::vec2 displacement, std::span<const Solid> solids) {
    MoveResult result;
    const float half = width * 0.5f;

    // X sweep: the nearest wall face ahead among solids that share the box's height.
    if (displacement.x != 0.0f) {
        const float bottom = feet.y;
        const float top = feet.y + height;
        float x = feet.x + displacement.x;
        for (const Solid& solid : solids) {
            if (solid.oneWay || !rangesOverlap(bottom, top, solid.box.min.y, solid.box.max.y)) continue;
            if (displacement.x > 0.0f && feet.x + half <= solid.box.min.x + kContactSlop) {
                const float stop = solid.box.min.x - half;
                if (stop < x) { x = stop; result.hitWall = true; }
            } else if (displacement.x < 0.0f && feet.x - half >= solid.box.max.x - kContactSlop) {
                const float stop = solid.box.max.x + half;
                if (stop > x) { x = stop; result.hitWall = true; }
            }
        }
        feet.x = x;
    }

    // Y sweep at the new x: the nearest floor below or ceiling above.
    if (displacement.y != 0.0f) {
        const float left = feet.x - half;
        const float right = feet.x + half;
        float y = feet.y + displacement.y;
        for (const Solid& solid : solids) {
            if (!rangesOverlap(left, right, solid.box.min.x, solid.box.max.x)) continue;
            if (displacement.y < 0.0f && feet.y >= solid.box.max.y - kContactSlop) {
                const float stop = solid.box.max.y;
                if (stop > y) { y = stop; result.hitFloor = true; }
            } else if (displacement.y > 0.0f && !solid.oneWay && feet.y + height <= solid.box.min.y + kContactSlop) {
                const float stop = solid.box.min.y - height;
                if (stop < y) { y = stop; result.hitCeiling = true; }
            }
        }
        feet.y = y;
    }
    result.feet = feet;
    return result;
}

bool boxBlocked(glm::vec2 feet, float width, float height, std::span<const Solid> solids) {
    const Aabb box = Aabb::fromFeet(feet, width, height);
    return std::any_of(solids.begin(), solids.end(),
                       [&](const Solid& solid) { return !solid.oneWay && solid.box.overlaps(box); });
}

} // namespace sw::game
