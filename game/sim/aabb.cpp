#include "sim/aabb.hpp"

#include <algorithm>
#include <cmath>

namespace sw::game {

std::optional<float> rayHitDistance(glm::vec2 origin, glm::vec2 direction, float maxDistance, const Aabb& box) {
    // Slab test: intersect the ray's parameter interval with each axis' slab.
    float enter = 0.0f;
    float exit = maxDistance;
    for (int axis = 0; axis < 2; ++axis) {
        const float o = origin[axis];
        const float d = direction[axis];
        const float lo = box.min[axis];
        const float hi = box.max[axis];
        if (std::fabs(d) < 1e-12f) {
            if (o < lo || o > hi) return std::nullopt; // parallel and outside the slab
            continue;
        }
        float t0 = (lo - o) / d;
        float t1 = (hi - o) / d;
        if (t0 > t1) std::swap(t0, t1);
        enter = std::max(enter, t0);
        exit = std::min(exit, t1);
        if (enter > exit) return std::nullopt;
    }
    return enter;
}

} // namespace sw::game
