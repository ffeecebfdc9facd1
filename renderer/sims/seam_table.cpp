#include "seam_table.hpp"

#include "sims/sims_shared.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

namespace sw::sims {
namespace {

uint32_t index(BloodSide side) { return static_cast<uint32_t>(side); }
BloodSide opposite(BloodSide side) { return static_cast<BloodSide>(index(side) ^ 1u); }

bool gridNeighbour(const BloodSurface& surface, uint32_t texel, BloodSide side, uint32_t& neighbour) {
    const uint32_t x = texel % surface.width, y = texel / surface.width;
    switch (side) {
    case BloodSide::NegX: neighbour = texel - 1; return x > 0;
    case BloodSide::PosX: neighbour = texel + 1; return x + 1 < surface.width;
    case BloodSide::NegY: neighbour = texel - surface.width; return y > 0;
    case BloodSide::PosY: neighbour = texel + surface.width; return y + 1 < surface.height;
    }
    return false;
}

uint32_t tileOf(const BloodSurface& surface, uint32_t texel) {
    return (texel / surface.width / SW_BLOOD_TILE_SIZE) * surface.tilesX() + texel % surface.width / SW_BLOOD_TILE_SIZE;
}

std::string describe(const BloodSeamLink& link) {
    return "seam link " + std::to_string(link.a) + ":" + std::to_string(index(link.sideA)) + " - " + std::to_string(link.b) +
           ":" + std::to_string(index(link.sideB));
}

} // namespace

BloodSeamTable buildSeamTable(const BloodSurface& surface) {
    BloodSeamTable table;
    if (surface.seams.empty()) return table;
    const size_t texels = surface.texels();
    table.texelSlots.assign(texels, 0);
    table.tileSeams.assign(size_t{4} * surface.tilesX() * surface.tilesY(), 0);
    // The entry for a texel's side, its slot made on first use.
    const auto entry = [&](uint32_t texel, BloodSide side) -> uint32_t& {
        if (table.texelSlots[texel] == 0) {
            table.slotSides.insert(table.slotSides.end(), 4, SW_BLOOD_SEAM_GRID);
            table.texelSlots[texel] = static_cast<uint32_t>(table.slotSides.size() / 4);
        }
        return table.slotSides[size_t{4} * (table.texelSlots[texel] - 1) + index(side)];
    };
    for (const BloodSeamLink& link : surface.seams) {
        if (link.a >= texels || link.b >= texels || index(link.sideA) > 3 || index(link.sideB) > 3)
            throw std::invalid_argument(describe(link) + ": outside the " + std::to_string(surface.width) + "x" +
                                        std::to_string(surface.height) + " grid");
        if (link.a == link.b && link.sideA == link.sideB) throw std::invalid_argument(describe(link) + ": joins a side to itself");
        for (const auto& [texel, side, other, otherSide] :
             {std::tuple{link.a, link.sideA, link.b, link.sideB}, std::tuple{link.b, link.sideB, link.a, link.sideA}}) {
            uint32_t& across = entry(texel, side);
            if (across != SW_BLOOD_SEAM_GRID) throw std::invalid_argument(describe(link) + ": a side joined twice");
            across = 1u + 4u * other + index(otherSide);
        }
    }
    // The grid neighbours the seams bypass: their sides facing the joined texels close,
    // or blood would still flow one way across the old adjacency and not back.
    for (const BloodSeamLink& link : surface.seams) {
        for (const auto& [texel, side] : {std::pair{link.a, link.sideA}, std::pair{link.b, link.sideB}}) {
            uint32_t bypassed = 0;
            if (!gridNeighbour(surface, texel, side, bypassed)) continue;
            uint32_t& facing = entry(bypassed, opposite(side));
            if (facing == SW_BLOOD_SEAM_GRID) facing = SW_BLOOD_SEAM_WALL;
        }
    }
    // Tiles a seam joins: each dispatches when the other moves (blood_tiles.comp).
    const auto join = [&](uint32_t tile, uint32_t other, const BloodSeamLink& link) {
        uint32_t* seams = &table.tileSeams[size_t{4} * tile];
        if (std::find(seams, seams + 4, other + 1) != seams + 4) return;
        uint32_t* free = std::find(seams, seams + 4, 0u);
        if (free == seams + 4) throw std::invalid_argument(describe(link) + ": tile " + std::to_string(tile) + " joined to more than 4 tiles");
        *free = other + 1;
    };
    for (const BloodSeamLink& link : surface.seams) {
        const uint32_t tileA = tileOf(surface, link.a), tileB = tileOf(surface, link.b);
        if (tileA == tileB) continue;
        join(tileA, tileB, link);
        join(tileB, tileA, link);
    }
    return table;
}

bool neighbourAcross(const BloodSurface& surface, const BloodSeamTable& table, uint32_t texel, BloodSide side,
                     uint32_t& neighbour, BloodSide& back) {
    if (!table.empty()) {
        if (const uint32_t slot = table.texelSlots[texel]; slot != 0) {
            const uint32_t across = table.slotSides[size_t{4} * (slot - 1) + index(side)];
            if (across == SW_BLOOD_SEAM_WALL) return false;
            if (across != SW_BLOOD_SEAM_GRID) {
                neighbour = (across - 1) / 4;
                back = static_cast<BloodSide>((across - 1) % 4);
                return true;
            }
        }
    }
    back = opposite(side);
    return gridNeighbour(surface, texel, side, neighbour);
}

} // namespace sw::sims
