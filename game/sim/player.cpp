#include "sim/player.hpp"

#include "sim/fixed_step.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace sw::game {
namespace {

float approach(float value, float target, float maxDelta) {
    if (value < target) return std::min(value + maxDelta, target);
    return std::max(value - maxDelta, target);
}

void updateAim(Player& player, const InputFrame& input, float moveDirection) {
    if (glm::length(input.aim) > 1e-3f) {
        player.aim = glm::normalize(input.aim);
        if (std::fabs(player.aim.x) > 1e-3f) player.facing = player.aim.x > 0.0f ? 1 : -1;
    } else {
        if (moveDirection != 0.0f) player.facing = moveDirection > 0.0f ? 1 : -1;
        player.aim = {static_cast<float>(player.facing), 0.0f};
    }
}

void updateCrouch(Player& player, const InputFrame& input, const Level& level, const PlayerTuning& tuning) {
    if (input.held(Button::Crouch)) {
        player.crouching = true;
    } else if (player.crouching && !boxBlocked(player.feet, tuning.width, tuning.standingHeight, level.solids)) {
        player.crouching = false; // stands up only where there is headroom
    }
}

void updateJump(Player& player, const InputFrame& input, const PlayerTuning& tuning) {
    if (pressedThisStep(input, player.previousInput, Button::Jump)) player.jumpBufferStepsLeft = tuning.jumpBufferSteps + 1;
    const bool canJump = player.grounded || player.coyoteStepsLeft > 0;
    if (player.jumpBufferStepsLeft > 0 && canJump) {
        player.velocity.y = jumpLaunchSpeed(tuning);
        player.grounded = false;
        player.risingFromJump = true;
        player.coyoteStepsLeft = 0;
        player.jumpBufferStepsLeft = 0;
    }
    if (player.jumpBufferStepsLeft > 0) --player.jumpBufferStepsLeft;
    if (!player.grounded && player.coyoteStepsLeft > 0) --player.coyoteStepsLeft;

    // Variable height: letting go while still rising keeps only part of the speed.
    if (player.risingFromJump) {
        if (player.velocity.y <= 0.0f) {
            player.risingFromJump = false;
        } else if (!input.held(Button::Jump)) {
            player.velocity.y *= tuning.jumpCutFactor;
            player.risingFromJump = false;
        }
    }
}

} // namespace

float jumpLaunchSpeed(const PlayerTuning& tuning) {
    // Discrete apex ~ v^2/(2g) - v*dt/2; solve that for v.
    const float half = tuning.gravity * kStepSeconds * 0.5f;
    return half + std::sqrt(half * half + 2.0f * tuning.gravity * tuning.jumpApexHeight);
}

void stepPlayerMovement(Player& player, const InputFrame& input, const Level& level, const PlayerTuning& tuning) {
    player.previousFeet = player.feet;
    const float moveDirection = (input.held(Button::Right) ? 1.0f : 0.0f) - (input.held(Button::Left) ? 1.0f : 0.0f);
    updateAim(player, input, moveDirection);
    updateCrouch(player, input, level, tuning);

    const float speed = player.crouching && player.grounded ? tuning.crouchSpeed : tuning.runSpeed;
    const float acceleration = player.grounded ? tuning.groundAcceleration : tuning.airAcceleration;
    player.velocity.x = approach(player.velocity.x, moveDirection * speed, acceleration * kStepSeconds);

    updateJump(player, input, tuning);
    player.velocity.y = std::max(player.velocity.y - tuning.gravity * kStepSeconds, -tuning.maxFallSpeed);

    const MoveResult moved = moveBox(player.feet, tuning.width, player.height(tuning), player.velocity * kStepSeconds, level.solids);
    player.feet = moved.feet;
    if (moved.hitWall) player.velocity.x = 0.0f;
    if (moved.hitCeiling) {
        player.velocity.y = 0.0f;
        player.risingFromJump = false;
    }
    player.grounded = moved.hitFloor;
    if (moved.hitFloor) {
        player.velocity.y = 0.0f;
        player.coyoteStepsLeft = tuning.coyoteSteps;
    }
}

} // namespace sw::game
