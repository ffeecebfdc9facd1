#include "sim/world.hpp"

#include "sim/hitscan.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace sw::game {
namespace {

constexpr float kDamagePerBloodUnit = 20.0f; // a 20-damage wound sprays one unit of blood

} // namespace

World::World(Level level, WeaponTable weapons, std::uint64_t seed, WorldConfig config)
    : level_(std::move(level)), weapons_(weapons), config_(config), rng_(seed) {
    player_.feet = level_.playerSpawn;
    player_.previousFeet = player_.feet;
    player_.health = config_.player.maxHealth;
    // The player starts with the weak pistol, a full magazine and one spare.
    player_.arsenal.give(WeaponId::Pistol, weapons_);
    player_.arsenal.addAmmo(WeaponId::Pistol, weapons_[WeaponId::Pistol].magazine, weapons_);
    for (const EnemySpawn& spawn : level_.enemies) enemies_.push_back(spawnEnemy(spawn, weapons_, config_.enemy));
    for (const PickupSpawn& item : level_.pickups) pickups_.push_back({item, false});
}

void World::emit(EventKind kind, glm::vec2 position, glm::vec2 direction, float amount, int subject) {
    events_.push_back({kind, position, direction, amount, subject});
}

// The order is part of the game's definition: changing it changes every replay's hash.
void World::step(const InputFrame& input) {
    events_.clear();
    if (status_ == WorldStatus::Complete) return;
    ++stepCount_;
    stepPlayer(input);
    stepEnemies();
    if (player_.alive()) {
        collectPickups();
        touchTriggers();
    }
    player_.previousInput = input;
}

void World::stepPlayer(const InputFrame& input) {
    if (!player_.alive()) {
        player_.previousFeet = player_.feet;
        if (--player_.respawnStepsLeft <= 0) respawnPlayer();
        return;
    }
    stepPlayerMovement(player_, input, level_, config_.player);
    playerWeapons(input);
    if (player_.feet.y < level_.killPlaneY) damagePlayer(player_.health, {0.0f, -1.0f}, player_.feet);
}

void World::playerWeapons(const InputFrame& input) {
    Arsenal& arsenal = player_.arsenal;
    arsenal.advance(weapons_);
    const InputFrame& previous = player_.previousInput;
    const int cycle = (pressedThisStep(input, previous, Button::NextWeapon) ? 1 : 0) -
                      (pressedThisStep(input, previous, Button::PreviousWeapon) ? 1 : 0);
    if (cycle != 0 && arsenal.cycle(cycle))
        emit(EventKind::WeaponSwitched, player_.feet, {}, 0.0f, static_cast<int>(arsenal.current));
    if (pressedThisStep(input, previous, Button::Reload) && arsenal.startReload(weapons_))
        emit(EventKind::ReloadStarted, player_.feet, {}, 0.0f, -1);

    const bool trigger = weapons_[arsenal.current].automatic ? input.held(Button::Fire)
                                                             : pressedThisStep(input, previous, Button::Fire);
    if (!trigger) return;
    if (arsenal.currentSlot().magazine == 0) {
        // Pulling the trigger on an empty magazine reloads, if there is anything to load.
        if (arsenal.startReload(weapons_)) emit(EventKind::ReloadStarted, player_.feet, {}, 0.0f, -1);
        return;
    }
    if (arsenal.fire(weapons_)) firePlayerWeapon();
}

void World::firePlayerWeapon() {
    const WeaponStats& weapon = weapons_[player_.arsenal.current];
    const glm::vec2 muzzle = player_.chest(config_.player);
    emit(EventKind::Shot, muzzle, player_.aim, static_cast<float>(weapon.pellets), -1);

    std::vector<Aabb> targets;
    targets.reserve(enemies_.size());
    for (const Enemy& enemy : enemies_) targets.push_back(enemy.alive() ? enemy.box(config_.enemy) : Aabb{});

    for (int pellet = 0; pellet < weapon.pellets; ++pellet) {
        const glm::vec2 direction = deviate(player_.aim, weapon.spreadRadians, rng_);
        const PelletResult hit = tracePellet(level_, muzzle, direction, weapon.range, targets);
        emit(EventKind::Tracer, muzzle, direction, hit.distance, -1);
        if (hit.hitLevel) emit(EventKind::Impact, hit.end, direction, 0.0f, -1);
        if (hit.target < 0) continue;
        Enemy& enemy = enemies_[static_cast<std::size_t>(hit.target)];
        if (!enemy.alive()) continue; // an earlier pellet of this shot killed it
        emit(EventKind::EnemyHit, hit.end, direction, static_cast<float>(weapon.damage), hit.target);
        emit(EventKind::BloodSpray, hit.end, direction, static_cast<float>(weapon.damage) / kDamagePerBloodUnit, hit.target);
        if (hitEnemy(enemy, weapon.damage, direction, config_.enemy)) killEnemy(hit.target, hit.end, direction);
    }
}

void World::stepEnemies() {
    EnemyView view;
    view.playerFeet = player_.feet;
    view.playerChest = player_.chest(config_.player);
    view.playerAlive = player_.alive();
    for (std::size_t i = 0; i < enemies_.size(); ++i) {
        const EnemyShot shot = stepEnemy(enemies_[i], level_.enemies[i], level_, view, weapons_, config_.enemy, rng_);
        if (shot.fired) fireEnemyShot(static_cast<int>(i), shot);
    }
}

void World::fireEnemyShot(int enemyIndex, const EnemyShot& shot) {
    const WeaponStats& weapon = weapons_[enemies_[static_cast<std::size_t>(enemyIndex)].arsenal.current];
    emit(EventKind::Shot, shot.muzzle, shot.aim, static_cast<float>(weapon.pellets), enemyIndex);
    const Aabb target = player_.alive() ? player_.box(config_.player) : Aabb{};
    int damage = 0;
    glm::vec2 wound{0.0f};
    glm::vec2 woundDirection{0.0f};
    for (int pellet = 0; pellet < weapon.pellets; ++pellet) {
        const glm::vec2 direction = deviate(shot.aim, weapon.spreadRadians, rng_);
        const PelletResult hit = tracePellet(level_, shot.muzzle, direction, weapon.range, std::span<const Aabb>(&target, 1));
        emit(EventKind::Tracer, shot.muzzle, direction, hit.distance, enemyIndex);
        if (hit.hitLevel) emit(EventKind::Impact, hit.end, direction, 0.0f, enemyIndex);
        if (hit.target < 0) continue;
        damage += weapon.damage;
        wound = hit.end;
        woundDirection = direction;
    }
    // Guards' bullets are scaled down once per shot so rounding does not depend on pellets.
    const int scaled = static_cast<int>(std::lround(static_cast<float>(damage) * config_.enemy.damageScale));
    if (scaled > 0) damagePlayer(scaled, woundDirection, wound);
}

void World::damagePlayer(int damage, glm::vec2 direction, glm::vec2 wound) {
    if (!player_.alive()) return;
    player_.health = std::max(0, player_.health - damage);
    emit(EventKind::PlayerHurt, wound, direction, static_cast<float>(damage), -1);
    emit(EventKind::BloodSpray, wound, direction, static_cast<float>(damage) / kDamagePerBloodUnit, -1);
    if (player_.alive()) return;
    ++deaths_;
    player_.respawnStepsLeft = config_.player.respawnDelaySteps;
    player_.arsenal.reloadStepsLeft = 0;
    emit(EventKind::PlayerDied, player_.feet, direction, 0.0f, -1);
}

void World::killEnemy(int enemyIndex, glm::vec2 wound, glm::vec2 direction) {
    const Enemy& enemy = enemies_[static_cast<std::size_t>(enemyIndex)];
    const EnemySpawn& spawn = level_.enemies[static_cast<std::size_t>(enemyIndex)];
    emit(EventKind::EnemyKilled, enemy.feet, direction, 0.0f, enemyIndex);
    // A death sprays more than a wound; the blood field takes it from here.
    emit(EventKind::BloodSpray, wound, direction, 3.0f, enemyIndex);
    // A pistol guard drops ammo; the others drop their weapon (ammo if already owned).
    PickupSpawn drop;
    drop.position = enemy.feet + glm::vec2(0.0f, 0.4f);
    drop.kind = spawn.weapon == WeaponId::Pistol ? PickupKind::Ammo : PickupKind::Weapon;
    drop.weapon = spawn.weapon;
    drop.rounds = spawn.dropAmmo;
    pickups_.push_back({drop, false});
}

void World::collectPickups() {
    const Aabb body = player_.box(config_.player);
    Arsenal& arsenal = player_.arsenal;
    for (std::size_t i = 0; i < pickups_.size(); ++i) {
        Pickup& pickup = pickups_[i];
        if (pickup.taken || !pickup.box().overlaps(body)) continue;
        const WeaponId weapon = pickup.item.weapon;
        int taken = 0;
        if (pickup.item.kind == PickupKind::Weapon && !arsenal.slot(weapon).owned) {
            arsenal.slot(weapon).owned = true;
            const int loaded = std::min(pickup.item.rounds, weapons_[weapon].magazine);
            arsenal.slot(weapon).magazine = loaded;
            taken = loaded + arsenal.addAmmo(weapon, pickup.item.rounds - loaded, weapons_);
            arsenal.current = weapon; // a new weapon is drawn at once
            arsenal.reloadStepsLeft = 0;
            emit(EventKind::WeaponSwitched, player_.feet, {}, 0.0f, static_cast<int>(weapon));
            pickup.item.rounds -= taken;
            pickup.taken = true; // the weapon itself is gone even if some rounds did not fit
        } else {
            taken = arsenal.addAmmo(weapon, pickup.item.rounds, weapons_);
            pickup.item.rounds -= taken;
            pickup.taken = pickup.item.rounds <= 0; // at the cap the rest stays for later
        }
        if (taken > 0 || pickup.taken) emit(EventKind::PickupTaken, pickup.item.position, {}, static_cast<float>(taken), static_cast<int>(i));
    }
}

void World::touchTriggers() {
    const Aabb body = player_.box(config_.player);
    for (std::size_t i = 0; i < level_.checkpoints.size(); ++i) {
        if (static_cast<int>(i) <= activeCheckpoint_ || !level_.checkpoints[i].trigger.overlaps(body)) continue;
        activeCheckpoint_ = static_cast<int>(i); // checkpoints only count forward
        emit(EventKind::CheckpointReached, level_.checkpoints[i].respawnFeet, {}, 0.0f, activeCheckpoint_);
    }
    if (level_.exit.overlaps(body)) {
        status_ = WorldStatus::Complete;
        emit(EventKind::LevelComplete, player_.feet, {}, 0.0f, -1);
    }
}

void World::respawnPlayer() {
    const glm::vec2 feet = activeCheckpoint_ >= 0 ? level_.checkpoints[static_cast<std::size_t>(activeCheckpoint_)].respawnFeet
                                                  : level_.playerSpawn;
    Arsenal arsenal = player_.arsenal; // weapons and ammo survive death
    player_ = Player{};
    player_.arsenal = arsenal;
    player_.feet = feet;
    player_.previousFeet = feet;
    player_.health = config_.player.maxHealth;
    // Never respawn unarmed: the pistol gets at least one magazine.
    WeaponSlot& pistol = player_.arsenal.slot(WeaponId::Pistol);
    pistol.magazine = std::max(pistol.magazine, weapons_[WeaponId::Pistol].magazine);
    for (Enemy& enemy : enemies_) calmEnemy(enemy);
    emit(EventKind::PlayerRespawned, feet, {}, 0.0f, -1);
}

} // namespace sw::game
