#pragma once
// The overlay's bitmap font: printable ASCII in 5x7 glyphs, each in an 8x8 cell of a
// 16x6-cell atlas (128x48 texels). One more cell is solid, so rectangles and text share
// one texture and one draw. Letters are upper case; a lower-case letter draws as its capital.
#include <cstdint>
#include <vector>

namespace sw::render {

struct FontAtlasLayout {
    static constexpr uint32_t kCellSize = 8;  // texels per cell side
    static constexpr uint32_t kColumns = 16;
    static constexpr uint32_t kRows = 6;
    static constexpr uint32_t kWidth = kColumns * kCellSize;
    static constexpr uint32_t kHeight = kRows * kCellSize;
    static constexpr uint32_t kGlyphWidth = 5, kGlyphHeight = 7;
    static constexpr char kFirst = ' ', kLast = '~';
    static constexpr uint32_t kSolidCell = kLast - kFirst + 1; // after '~'
};

// The cell a character draws from: its glyph, its capital's, or '?' for anything unprintable.
uint32_t glyphCell(char c);

// Whether the glyph of `c` covers texel (x, y) of its cell (y down, x, y < 8).
bool glyphCovers(char c, uint32_t x, uint32_t y);

// RGBA8 texels, premultiplied white: every channel holds the coverage (0 or 255).
std::vector<uint8_t> fontAtlasTexels();

} // namespace sw::render
