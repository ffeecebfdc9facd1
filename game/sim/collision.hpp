#pragma once
// Swept-box movement: a character's box moves by a whole step's displacement and stops
// at the first solid face on its way, however fast it moves, so nothing tunnels
// through thin walls. The x move is resolved first, then the y move (axis-separated
// sweeps), which lets a character slide along floors and walls without snagging.
#include "sim/aabb.hpp"

#include <span>

namespace sw::game {

struct Solid {
    Aabb box;
    // One-way platforms block only from above, and only what was above their top
    // before the move: characters jump up through them and land on them.
    bool oneWay = false;
};

struct MoveResult {
    glm::vec2 feet{0.0f}; // where the box's bottom centre ended
    bool hitFloor = false;
    bool hitCeiling = false;
    bool hitWall = false;
};

MoveResult moveBox(glm::vec2 feet, float width, float height, glm::vec2 displacement, std::span<const Solid> solids);

// True when a box of this size at feet would overlap a solid (one-way platforms ignored:
// one can always stand up inside one).
bool boxBlocked(glm::vec2 feet, float width, float height, std::span<const Solid> solids);

} // namespace sw::game
