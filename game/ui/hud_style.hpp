#pragma once
// The HUD's palette and size: one place for the colours the HUD and the menu share
// (the spec's art direction: rust and sodium light on a dark hull).
#include "overlay_list.hpp"

#include <algorithm>
#include <cmath>

namespace sw::game {

inline constexpr render::OverlayColor kHudText{0.95f, 0.86f, 0.62f, 1.0f};      // sodium lamp
inline constexpr render::OverlayColor kHudDim{0.55f, 0.50f, 0.40f, 1.0f};
inline constexpr render::OverlayColor kHudHighlight{0.95f, 0.62f, 0.16f, 1.0f}; // selected item, current weapon
inline constexpr render::OverlayColor kHudPanel{0.02f, 0.02f, 0.025f, 0.62f};
inline constexpr render::OverlayColor kHudShade{0.01f, 0.01f, 0.012f, 0.78f};
inline constexpr render::OverlayColor kHudHealth{0.72f, 0.04f, 0.03f, 1.0f};    // blood red
inline constexpr render::OverlayColor kHudHealthLow{1.0f, 0.18f, 0.05f, 1.0f};
inline constexpr render::OverlayColor kHudReload{0.85f, 0.85f, 0.80f, 1.0f};
inline constexpr render::OverlayColor kHudEmpty{0.20f, 0.19f, 0.18f, 0.9f};

// Font texels per pixel: whole numbers keep the pixel font crisp; one step per 240 lines.
inline float hudScale(float height) { return std::max(1.0f, std::floor(height / 240.0f)); }

} // namespace sw::game
