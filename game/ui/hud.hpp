#pragma once
// The in-game HUD as an overlay: health, the weapon with its magazine and reserve, a
// reload bar, the four weapon slots, and messages (checkpoint, death, level complete).
#include "sim/world.hpp"

#include "overlay_list.hpp"

namespace sw::game {

// What the HUD shows, read from the world (and a few steps of memory for messages).
struct HudState {
    int health = 0, maxHealth = 100;
    WeaponId weapon = WeaponId::Pistol;
    int magazine = 0, magazineSize = 0, reserve = 0;
    float reloadProgress = -1.0f; // 0 to 1 while reloading, else negative
    std::array<bool, kWeaponCount> owned{};
    std::string message;          // centre of the screen, empty for none
};

class Hud {
public:
    // Call once per simulation step: remembers messages for a while after their event.
    void observe(const World& world);
    HudState state(const World& world) const;
    void draw(render::OverlayList& overlay, const HudState& state, float width, float height) const;

private:
    std::string message_;
    int messageStepsLeft_ = 0;
};

} // namespace sw::game
