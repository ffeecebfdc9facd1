#pragma once
// Every gameplay tunable of the player and the enemies, in one place. Units: metres,
// seconds (converted to 60 Hz steps where the simulation counts steps), health points.
// The weapons' numbers live in assets/data/weapons.json instead.
namespace sw::game {

struct PlayerTuning {
    // Body
    float width = 0.8f;            // fits through a 1 m gap with room to spare
    float standingHeight = 1.8f;
    float crouchingHeight = 1.1f;  // ducks under 1.2 m cover; shots aimed at chest height miss
    int maxHealth = 100;

    // Running
    float runSpeed = 6.0f;          // m/s
    float crouchSpeed = 2.2f;       // crouch-walking is deliberately slow
    float groundAcceleration = 60.0f; // m/s^2: full speed in 0.1 s, responsive but not instant
    float airAcceleration = 30.0f;    // half of it: some air control, committed jumps

    // Jumping
    float gravity = 32.0f;          // m/s^2, ~3 g: snappy platformer arcs
    float maxFallSpeed = 22.0f;     // terminal velocity keeps long falls readable
    float jumpApexHeight = 2.4f;    // a held jump clears a 2.2 m ledge (a red balcony)
    float jumpCutFactor = 0.4f;     // vertical speed kept when jump is released while rising
    int coyoteSteps = 6;            // 0.1 s after leaving a ledge a jump still counts
    int jumpBufferSteps = 6;        // 0.1 s before landing a jump press is remembered

    // Combat and death
    float chestHeightFraction = 0.72f; // shots leave, and enemies aim at, this height
    int respawnDelaySteps = 90;        // 1.5 s between death and respawn at the checkpoint
};

struct EnemyTuning {
    float width = 0.8f;
    float standingHeight = 1.8f;
    float crouchingHeight = 1.1f;   // crouched behind cover, chest-high shots pass over
    int maxHealth = 100;

    float walkSpeed = 1.8f;         // patrol pace
    float chaseSpeed = 3.5f;        // closing in, still slower than the player's run
    float acceleration = 30.0f;
    float gravity = 32.0f;
    float maxFallSpeed = 22.0f;
    int patrolWaitSteps = 60;       // pause at each patrol end, looking around

    // Perception
    float viewRange = 14.0f;        // about one screen: they see what the player sees
    float viewHalfAngleDegrees = 60.0f; // a patrolling guard does not see behind him
    int reactionSteps = 30;         // 0.5 s from noticing to the first shot: time to react
    int memorySteps = 180;          // 3 s searching after losing sight
    float eyeHeightFraction = 0.85f;

    // Tactics (see chooseTactic)
    float preferredRangeFraction = 0.6f; // closes in until within this part of its weapon's range
    float coverSearchRadius = 6.0f;      // only cover this close is worth running to
    float coverHealthFraction = 0.5f;    // below this much health it seeks cover even out of range
    int coverHideSteps = 50;             // crouched behind cover (reloading, safe) ...
    int coverPeekSteps = 40;             // ... then stands and shoots for this long

    // Shooting and being shot
    float aimErrorDegrees = 3.0f;   // on top of the weapon's spread: guards are not marksmen
    float damageScale = 0.35f;      // guards' bullets hurt less: a careful player survives
    int extraFireDelaySteps = 20;   // guards pause between shots longer than the weapon needs
    int hitStunSteps = 14;          // a hit staggers: no moving or shooting for ~0.25 s
    float hitKnockbackSpeed = 2.5f;
};

} // namespace sw::game
