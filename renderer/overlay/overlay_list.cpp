#include "overlay_list.hpp"

#include "overlay_font.hpp"

namespace sw::render {
namespace {

using L = FontAtlasLayout;
constexpr float kAdvance = L::kGlyphWidth + 1; // texels from one glyph to the next

} // namespace

void OverlayList::add(float x, float y, float width, float height, uint32_t cell, float cellWidth, OverlayColor color) {
    const float cellX = static_cast<float>((cell % L::kColumns) * L::kCellSize);
    const float cellY = static_cast<float>((cell / L::kColumns) * L::kCellSize);
    OverlayQuad quad{};
    quad.x = x;
    quad.y = y;
    quad.width = width;
    quad.height = height;
    quad.u0 = cellX / L::kWidth;
    quad.v0 = cellY / L::kHeight;
    quad.u1 = (cellX + cellWidth) / L::kWidth;
    quad.v1 = (cellY + L::kCellSize) / L::kHeight;
    quad.r = color.r * color.a;
    quad.g = color.g * color.a;
    quad.b = color.b * color.a;
    quad.a = color.a;
    quads_.push_back(quad);
}

void OverlayList::rect(float x, float y, float width, float height, OverlayColor color) {
    if (width <= 0 || height <= 0) return;
    add(x, y, width, height, L::kSolidCell, L::kCellSize, color);
}

void OverlayList::frame(float x, float y, float width, float height, float thickness, OverlayColor color) {
    rect(x, y, width, thickness, color);
    rect(x, y + height - thickness, width, thickness, color);
    rect(x, y + thickness, thickness, height - 2 * thickness, color);
    rect(x + width - thickness, y + thickness, thickness, height - 2 * thickness, color);
}

float OverlayList::text(float x, float y, float scale, std::string_view text, OverlayColor color) {
    float pen = x;
    for (char c : text) {
        if (c != ' ') add(pen, y, kAdvance * scale, L::kCellSize * scale, glyphCell(c), kAdvance, color);
        pen += kAdvance * scale;
    }
    return pen - x;
}

float OverlayList::textWidth(std::string_view text, float scale) { return static_cast<float>(text.size()) * kAdvance * scale; }

float OverlayList::lineHeight(float scale) { return (L::kCellSize + 2) * scale; }

} // namespace sw::render
