#pragma once
// The blood field's edge table: for each texel side that a seam joins or closes, what is
// across it. The flux pass sends across a side to what is there, and the gather pass takes
// in from it, so mass crosses a seam exactly as it crosses between grid neighbours. The
// CPU models and the GPU read the same table (uploaded as is when the surface has seams).
// Layout and encodings are in sims_shared.h (SW_BLOOD_SEAM_*).
#include "blood_surface.hpp"

#include <cstdint>
#include <vector>

namespace sw::sims {

struct BloodSeamTable {
    std::vector<uint32_t> texelSlots;  // per texel: 0, or 1 + its slot
    std::vector<uint32_t> slotSides;   // 4 per slot, one per BloodSide: SW_BLOOD_SEAM_* or 1 + 4 * texel + side
    std::vector<uint32_t> tileSeams;   // 4 per tile: 0, or 1 + a tile that a seam joins it to
    bool empty() const { return slotSides.empty(); }
};

// Throws std::invalid_argument naming the link when a link leaves the grid, joins a side
// twice, or a tile would be joined to more than four others.
BloodSeamTable buildSeamTable(const BloodSurface& surface);

// What is across `side` of `texel`: true with the neighbour and the side of it facing back,
// false at a wall (a seam-closed side, or the grid's edge).
bool neighbourAcross(const BloodSurface& surface, const BloodSeamTable& table, uint32_t texel, BloodSide side,
                     uint32_t& neighbour, BloodSide& back);

} // namespace sw::sims
