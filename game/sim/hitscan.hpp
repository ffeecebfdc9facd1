#pragma once
// Hitscan shots: each pellet is a ray from the muzzle, deviated within the weapon's
// spread by the simulation's RNG, that stops at the nearest of the level and the targets.
#include "sim/aabb.hpp"
#include "sim/level.hpp"
#include "sim/rng.hpp"

#include <glm/vec2.hpp>

#include <span>

namespace sw::game {

// Rotates a unit direction by an angle (radians, counter-clockwise).
glm::vec2 rotated(glm::vec2 direction, float radians);

// The aim deviated by a uniform angle in [-spread, spread). Draws one number from rng
// even for zero spread, so the RNG sequence does not depend on the weapon.
glm::vec2 deviate(glm::vec2 aim, float spreadRadians, Pcg32& rng);

struct PelletResult {
    glm::vec2 direction{0.0f};
    glm::vec2 end{0.0f};    // where it stopped
    float distance = 0.0f;
    int target = -1;        // index into targets, or -1
    bool hitLevel = false;  // stopped by a solid
};

// targets: boxes that can be hit; an empty box (min == max) is skipped.
PelletResult tracePellet(const Level& level, glm::vec2 origin, glm::vec2 direction, float range, std::span<const Aabb> targets);

} // namespace sw::game
