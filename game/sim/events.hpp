#pragma once
// What happened during a step, for the renderer, the audio and the blood simulation to
// consume. World clears the list at the start of every step; events are outputs only
// and never feed back into the simulation (they are not part of the state hash).
#include <glm/vec2.hpp>

#include <vector>

namespace sw::game {

enum class EventKind : int {
    Shot,              // position: muzzle, direction: aim, amount: pellets, subject: shooter (-1 player)
    Tracer,            // position: muzzle, direction: pellet direction, amount: length travelled
    Impact,            // a pellet hit the level: position, direction of travel
    BloodSpray,        // position: wound, direction: of the spray, amount: ~1 per 20 damage; subject: enemy or -1
    EnemyHit,          // subject: enemy index, amount: damage
    EnemyKilled,       // subject: enemy index
    PlayerHurt,        // amount: damage
    PlayerDied,
    PlayerRespawned,   // position: feet
    ReloadStarted,     // subject: shooter (-1 player)
    WeaponSwitched,    // subject: weapon id
    PickupTaken,       // subject: pickup index, amount: rounds taken
    CheckpointReached, // subject: checkpoint index
    LevelComplete,
};

struct GameEvent {
    EventKind kind = EventKind::Shot;
    glm::vec2 position{0.0f};
    glm::vec2 direction{0.0f};
    float amount = 0.0f;
    int subject = -1;
};

using EventList = std::vector<GameEvent>;

} // namespace sw::game
