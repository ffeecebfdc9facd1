#pragma once
// What one frame drew and skipped, counted by the passes as they declare and record it.
#include <cstdint>

namespace sw::render {

struct FrameStatistics {
    uint32_t drawsSubmitted = 0;
    uint32_t drawsCulled = 0;  // outside the view's frustum (hidden draws are not counted)
    uint32_t shadowDraws = 0;
    bool shadowPassRun = false; // false when the map from an earlier frame still holds
    bool staticShadowsReused = false; // the pass copied the cached map of what never moves
    uint32_t shadowTilesCopied = 0;   // of the cache's 64x64 tiles, how many this frame restored
    uint32_t lightPasses = 0;   // per-light passes recorded (ps1.1), lights off screen skipped
    uint32_t lightPassPixels = 0; // the light passes' scissor areas, summed
    uint32_t drawLights = 0;    // point lights the lit draws read, summed (light_sets.hpp); ramp and unlit read none
    uint32_t postPasses = 0;    // full-resolution post passes (the composite's: 0 when all effects are off)
    uint32_t bloodFilmDraws = 0; // receivers drawn by the blood film's passes (0 without a field)
    bool transparentPassRun = false; // blended draws (particles) had their pass this frame, at any tier
};

} // namespace sw::render
