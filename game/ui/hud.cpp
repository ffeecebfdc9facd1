#include "hud.hpp"

#include "hud_style.hpp"

#include <algorithm>
#include <cctype>

namespace sw::game {
namespace {

constexpr int kMessageSteps = 120; // two seconds at 60 Hz

std::string upper(std::string_view text) {
    std::string out(text);
    for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return out;
}

} // namespace

void Hud::observe(const World& world) {
    if (messageStepsLeft_ > 0) --messageStepsLeft_;
    for (const GameEvent& event : world.events()) {
        const char* text = nullptr;
        switch (event.kind) {
        case EventKind::CheckpointReached: text = "CHECKPOINT"; break;
        case EventKind::PlayerDied: text = "YOU DIED"; break;
        case EventKind::LevelComplete: text = "LEVEL COMPLETE"; break;
        case EventKind::PickupTaken: text = "AMMO TAKEN"; break;
        default: break;
        }
        if (text) {
            message_ = text;
            messageStepsLeft_ = event.kind == EventKind::LevelComplete ? 1 << 30 : kMessageSteps;
        }
    }
}

HudState Hud::state(const World& world) const {
    const Player& player = world.player();
    const Arsenal& arsenal = player.arsenal;
    const WeaponStats& stats = world.weapons()[arsenal.current];
    HudState state;
    state.health = std::max(0, player.health);
    state.maxHealth = world.config().player.maxHealth;
    state.weapon = arsenal.current;
    state.magazine = arsenal.currentSlot().magazine;
    state.magazineSize = stats.magazine;
    state.reserve = arsenal.currentSlot().reserve;
    if (arsenal.reloading() && stats.reloadSteps > 0)
        state.reloadProgress = 1.0f - static_cast<float>(arsenal.reloadStepsLeft) / static_cast<float>(stats.reloadSteps);
    for (int w = 0; w < kWeaponCount; ++w) state.owned[static_cast<size_t>(w)] = arsenal.slots[static_cast<size_t>(w)].owned;
    if (messageStepsLeft_ > 0) state.message = message_;
    return state;
}

void Hud::draw(render::OverlayList& overlay, const HudState& state, float width, float height) const {
    using render::OverlayList;
    const float s = hudScale(height);
    const float margin = 6 * s, pad = 3 * s;

    // Health, top left: a bar with the number over it.
    const float barWidth = 72 * s, barHeight = 9 * s;
    overlay.rect(margin, margin, barWidth + 2 * pad, barHeight + OverlayList::lineHeight(s) + 2 * pad, kHudPanel);
    overlay.text(margin + pad, margin + pad, s, "HEALTH", kHudDim);
    const float barY = margin + pad + OverlayList::lineHeight(s);
    const float fraction = state.maxHealth > 0 ? std::clamp(float(state.health) / float(state.maxHealth), 0.0f, 1.0f) : 0.0f;
    overlay.rect(margin + pad, barY, barWidth, barHeight, kHudEmpty);
    overlay.rect(margin + pad, barY, barWidth * fraction, barHeight, fraction < 0.3f ? kHudHealthLow : kHudHealth);
    const std::string number = std::to_string(state.health);
    overlay.text(margin + pad + barWidth - OverlayList::textWidth(number, s) - s, barY + s, s, number, kHudText);

    // Weapon and ammunition, top right; the reload bar under them while reloading.
    const std::string name = upper(weaponName(state.weapon));
    const std::string ammo = std::to_string(state.magazine) + "/" + std::to_string(state.magazineSize) + "  +" +
                             std::to_string(state.reserve);
    const float panelWidth = std::max(OverlayList::textWidth(name, 2 * s), OverlayList::textWidth(ammo, s)) + 2 * pad;
    const float panelX = width - margin - panelWidth;
    const float panelHeight = OverlayList::lineHeight(2 * s) + 2 * OverlayList::lineHeight(s) + 2 * pad;
    overlay.rect(panelX, margin, panelWidth, panelHeight, kHudPanel);
    overlay.text(panelX + pad, margin + pad, 2 * s, name, kHudHighlight);
    const float ammoY = margin + pad + OverlayList::lineHeight(2 * s);
    overlay.text(panelX + pad, ammoY, s, ammo, state.magazine == 0 ? kHudHealthLow : kHudText);
    const float slotY = ammoY + OverlayList::lineHeight(s);
    if (state.reloadProgress >= 0.0f) {
        const float reloadWidth = panelWidth - 2 * pad;
        overlay.rect(panelX + pad, slotY, reloadWidth, 3 * s, kHudEmpty);
        overlay.rect(panelX + pad, slotY, reloadWidth * std::clamp(state.reloadProgress, 0.0f, 1.0f), 3 * s, kHudReload);
        overlay.text(panelX + pad, slotY + 4 * s, s, "RELOADING", kHudReload);
    } else {
        // The four weapon slots: owned ones lit, the current one highlighted.
        for (int w = 0; w < kWeaponCount; ++w) {
            const float x = panelX + pad + static_cast<float>(w) * 8 * s;
            const bool current = static_cast<int>(state.weapon) == w;
            const render::OverlayColor colour = current ? kHudHighlight : state.owned[size_t(w)] ? kHudText : kHudEmpty;
            overlay.rect(x, slotY, 6 * s, 4 * s, colour);
        }
    }

    if (!state.message.empty()) {
        const float scale = 2 * s;
        const float textWidth = OverlayList::textWidth(state.message, scale);
        const float x = (width - textWidth) * 0.5f, y = height * 0.28f;
        overlay.rect(x - pad, y - pad, textWidth + 2 * pad, OverlayList::lineHeight(scale) + pad, kHudPanel);
        overlay.text(x, y, scale, state.message, kHudText);
    }
}

} // namespace sw::game
