#pragma once
// Small builders shared by the game-core tests.
#include "sim/level.hpp"
#include "sim/player.hpp"
#include "sim/weapon_table.hpp"
#include "sim/world.hpp"

namespace sw::game::test {

inline const WeaponTable& shippedWeapons() {
    static const WeaponTable table = loadWeaponTable(SW_WEAPONS_JSON);
    return table;
}

inline Solid solid(float minX, float minY, float maxX, float maxY) { return {{{minX, minY}, {maxX, maxY}}, false}; }

// A long floor whose top is y = 0, nothing else.
inline Level flatLevel() {
    Level level;
    level.id = "flat";
    level.solids = {solid(-100.0f, -1.0f, 100.0f, 0.0f)};
    level.exit = {{500.0f, 500.0f}, {501.0f, 501.0f}}; // out of reach
    return level;
}

inline InputFrame buttons(std::initializer_list<Button> held, glm::vec2 aim = {0.0f, 0.0f}) {
    InputFrame frame;
    frame.aim = aim;
    for (Button button : held) frame.press(button);
    return frame;
}

// Steps the player until it is grounded (it spawns in the air a hair above the floor).
inline Player settledPlayer(const Level& level, const PlayerTuning& tuning, glm::vec2 feet = {0.0f, 0.0f}) {
    Player player;
    player.feet = feet;
    for (int i = 0; i < 5; ++i) {
        stepPlayerMovement(player, {}, level, tuning);
        player.previousInput = {};
    }
    return player;
}

// One player step with the press edge bookkeeping World would do.
inline void stepWith(Player& player, const InputFrame& input, const Level& level, const PlayerTuning& tuning) {
    stepPlayerMovement(player, input, level, tuning);
    player.previousInput = input;
}

} // namespace sw::game::test
