#include "sim/arsenal.hpp"

#include <algorithm>

namespace sw::game {

void Arsenal::give(WeaponId id, const WeaponTable& table) {
    WeaponSlot& weapon = slot(id);
    weapon.owned = true;
    weapon.magazine = table[id].magazine;
}

void Arsenal::advance(const WeaponTable& table) {
    if (cooldownSteps > 0) --cooldownSteps;
    if (reloadStepsLeft > 0 && --reloadStepsLeft == 0) {
        WeaponSlot& weapon = slot(current);
        const int wanted = table[current].magazine - weapon.magazine;
        const int loaded = infiniteReserve ? wanted : std::min(wanted, weapon.reserve);
        weapon.magazine += loaded;
        if (!infiniteReserve) weapon.reserve -= loaded;
    }
}

bool Arsenal::fire(const WeaponTable& table) {
    if (!readyToFire()) return false;
    --slot(current).magazine;
    cooldownSteps = table[current].fireIntervalSteps;
    return true;
}

bool Arsenal::startReload(const WeaponTable& table) {
    const WeaponSlot& weapon = currentSlot();
    if (reloading() || weapon.magazine >= table[current].magazine) return false;
    if (!infiniteReserve && weapon.reserve <= 0) return false;
    // A zero reload time still takes one step, so "reloading" is observable once.
    reloadStepsLeft = std::max(1, table[current].reloadSteps);
    return true;
}

bool Arsenal::cycle(int direction) {
    const int start = static_cast<int>(current);
    for (int offset = 1; offset < kWeaponCount; ++offset) {
        const int index = ((start + direction * offset) % kWeaponCount + kWeaponCount) % kWeaponCount;
        if (slots[static_cast<std::size_t>(index)].owned) {
            current = static_cast<WeaponId>(index);
            reloadStepsLeft = 0;
            return true;
        }
    }
    return false;
}

int Arsenal::addAmmo(WeaponId id, int rounds, const WeaponTable& table) {
    WeaponSlot& weapon = slot(id);
    const int taken = std::clamp(table[id].ammoCap - weapon.reserve, 0, std::max(0, rounds));
    weapon.reserve += taken;
    return taken;
}

} // namespace sw::game
