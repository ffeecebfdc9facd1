#pragma once
// The player character: its state and its movement step (run, jump with variable
// height, coyote time and buffering, crouch). Weapons and health are handled by World.
#include "sim/arsenal.hpp"
#include "sim/input.hpp"
#include "sim/level.hpp"
#include "sim/tuning.hpp"

#include <glm/vec2.hpp>

namespace sw::game {

struct Player {
    glm::vec2 feet{0.0f};          // bottom centre of the box
    glm::vec2 previousFeet{0.0f};  // at the start of the last step: the renderer lerps
    glm::vec2 velocity{0.0f};
    bool grounded = false;
    bool crouching = false;
    bool risingFromJump = false;   // a release of jump now cuts the rise short
    int facing = 1;                // +1 right, -1 left
    glm::vec2 aim{1.0f, 0.0f};     // unit aim direction
    int coyoteStepsLeft = 0;
    int jumpBufferStepsLeft = 0;

    int health = 100;
    int respawnStepsLeft = 0;      // > 0 while dead
    Arsenal arsenal;
    InputFrame previousInput;      // for press edges

    bool alive() const { return health > 0; }
    float height(const PlayerTuning& tuning) const { return crouching ? tuning.crouchingHeight : tuning.standingHeight; }
    Aabb box(const PlayerTuning& tuning) const { return Aabb::fromFeet(feet, tuning.width, height(tuning)); }
    glm::vec2 chest(const PlayerTuning& tuning) const {
        return feet + glm::vec2(0.0f, height(tuning) * tuning.chestHeightFraction);
    }
};

// The launch speed whose discrete arc (semi-implicit Euler at 60 Hz) peaks at
// tuning.jumpApexHeight; the continuous formula sqrt(2gh) would peak ~v*dt/2 lower.
float jumpLaunchSpeed(const PlayerTuning& tuning);

// One step of movement and aim. Press edges are taken against player.previousInput,
// which the caller updates after the whole step.
void stepPlayerMovement(Player& player, const InputFrame& input, const Level& level, const PlayerTuning& tuning);

} // namespace sw::game
