#pragma once
// A frame's 2D overlay (a HUD, a menu) as a list of textured quads in pixels, y down
// from the top-left corner. Rectangles and text both read the font atlas, so the whole
// list is one instanced draw. This layer knows shapes and text, not what they mean.
#include <cstdint>
#include <string_view>
#include <vector>

namespace sw::render {

struct OverlayColor {
    float r = 1, g = 1, b = 1, a = 1; // linear, not premultiplied
};

// One quad as the overlay shader reads it (a vertex-buffer instance).
struct OverlayQuad {
    float x, y, width, height;  // pixels
    float u0, v0, u1, v1;       // atlas coordinates
    float r, g, b, a;           // premultiplied
};

class OverlayList {
public:
    void rect(float x, float y, float width, float height, OverlayColor color);
    // A rectangle's border, `thickness` pixels wide, inside its bounds.
    void frame(float x, float y, float width, float height, float thickness, OverlayColor color);
    // Draws `text` with its top-left at (x, y), each font texel `scale` pixels; returns its width.
    float text(float x, float y, float scale, std::string_view text, OverlayColor color);
    static float textWidth(std::string_view text, float scale);
    static float lineHeight(float scale);

    const std::vector<OverlayQuad>& quads() const { return quads_; }
    bool empty() const { return quads_.empty(); }
    void clear() { quads_.clear(); }

private:
    void add(float x, float y, float width, float height, uint32_t cell, float cellWidth, OverlayColor color);
    std::vector<OverlayQuad> quads_;
};

} // namespace sw::render
