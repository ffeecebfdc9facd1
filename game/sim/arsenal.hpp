#pragma once
// Arsenal: the weapons one character carries, with each one's magazine and reserve,
// the fire cooldown and a reload in progress. The player and the enemies share it, so
// fire rates, magazines and reload times behave the same for both.
#include "sim/weapon_table.hpp"

#include <array>

namespace sw::game {

struct WeaponSlot {
    bool owned = false;
    int magazine = 0; // rounds loaded
    int reserve = 0;  // rounds carried, up to the weapon's ammo_cap
};

struct Arsenal {
    std::array<WeaponSlot, kWeaponCount> slots{};
    WeaponId current = WeaponId::Pistol;
    int cooldownSteps = 0;     // steps until the current weapon may fire again
    int reloadStepsLeft = 0;   // > 0 while reloading
    bool infiniteReserve = false; // enemies: reloads never run dry

    WeaponSlot& slot(WeaponId id) { return slots[static_cast<std::size_t>(id)]; }
    const WeaponSlot& slot(WeaponId id) const { return slots[static_cast<std::size_t>(id)]; }
    const WeaponSlot& currentSlot() const { return slot(current); }
    bool reloading() const { return reloadStepsLeft > 0; }

    // Gives the weapon with a full magazine (and nothing in reserve).
    void give(WeaponId id, const WeaponTable& table);

    // Once per step, before any action: runs the cooldown down, finishes reloads.
    void advance(const WeaponTable& table);

    bool readyToFire() const { return !reloading() && cooldownSteps == 0 && currentSlot().magazine > 0; }
    // Spends one round if ready; the caller then traces the pellets.
    bool fire(const WeaponTable& table);

    // Starts a reload if the magazine is not full and there are rounds to load.
    bool startReload(const WeaponTable& table);

    // Selects the next (+1) or previous (-1) owned weapon; cancels a reload.
    bool cycle(int direction);

    // Adds reserve rounds up to the weapon's cap; returns how many were taken.
    int addAmmo(WeaponId id, int rounds, const WeaponTable& table);
    int totalRounds(WeaponId id) const { return slot(id).magazine + slot(id).reserve; }
};

} // namespace sw::game
