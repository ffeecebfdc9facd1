#pragma once
// World: the whole game state and its fixed 60 Hz step. Given the same level, weapon
// table, seed and input stream it always reaches the same state (same stateHash), at
// any frame rate: nothing in it reads clocks, threads or unseeded randomness.
#include "sim/enemy.hpp"
#include "sim/events.hpp"
#include "sim/input.hpp"
#include "sim/level.hpp"
#include "sim/player.hpp"
#include "sim/rng.hpp"
#include "sim/tuning.hpp"
#include "sim/weapon_table.hpp"

#include <cstdint>
#include <vector>

namespace sw::game {

enum class WorldStatus : int { Playing = 0, Complete = 1 };

struct Pickup {
    PickupSpawn item;
    bool taken = false;
    Aabb box() const { return {item.position - glm::vec2(0.3f), item.position + glm::vec2(0.3f)}; }
};

struct WorldConfig {
    PlayerTuning player;
    EnemyTuning enemy;
};

class World {
public:
    World(Level level, WeaponTable weapons, std::uint64_t seed, WorldConfig config = {});

    // One fixed step. Once the level is complete further steps change nothing.
    void step(const InputFrame& input);

    // FNV-1a over a canonical serialisation of the state (world_hash.cpp).
    std::uint64_t stateHash() const;

    WorldStatus status() const { return status_; }
    std::uint64_t stepCount() const { return stepCount_; }
    int deaths() const { return deaths_; }
    int activeCheckpoint() const { return activeCheckpoint_; }
    const Player& player() const { return player_; }
    const std::vector<Enemy>& enemies() const { return enemies_; }
    const std::vector<Pickup>& pickups() const { return pickups_; }
    const EventList& events() const { return events_; } // from the last step only
    const Level& level() const { return level_; }
    const WeaponTable& weapons() const { return weapons_; }
    const WorldConfig& config() const { return config_; }

    // For tests and cheats: direct access to set up a situation.
    Player& mutablePlayer() { return player_; }
    std::vector<Enemy>& mutableEnemies() { return enemies_; }

private:
    void stepPlayer(const InputFrame& input);
    void playerWeapons(const InputFrame& input);
    void firePlayerWeapon();
    void stepEnemies();
    void fireEnemyShot(int enemyIndex, const EnemyShot& shot);
    void damagePlayer(int damage, glm::vec2 direction, glm::vec2 wound);
    void killEnemy(int enemyIndex, glm::vec2 wound, glm::vec2 direction);
    void collectPickups();
    void touchTriggers();
    void respawnPlayer();
    void emit(EventKind kind, glm::vec2 position, glm::vec2 direction, float amount, int subject);

    Level level_;
    WeaponTable weapons_;
    WorldConfig config_;
    Pcg32 rng_;
    Player player_;
    std::vector<Enemy> enemies_;
    std::vector<Pickup> pickups_;
    EventList events_;
    WorldStatus status_ = WorldStatus::Playing;
    std::uint64_t stepCount_ = 0;
    int deaths_ = 0;
    int activeCheckpoint_ = -1; // -1: respawn at the level's spawn
};

} // namespace sw::game
