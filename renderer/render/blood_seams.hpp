#pragma once
// The blood atlas's seams, found in the receivers' geometry: a triangle edge that two
// receiver triangles share in the world, with atlas UVs that differ on the two sides, is
// where one chart ends and another begins. Along it, each covered texel just inside one
// chart is linked to the one just inside the other (sims::BloodSeamLink), so blood that
// runs off the first chart's edge runs on in the second, whatever the charts' placement
// and turn in the atlas (a box's four sides and its top, a wall and the floor under it).
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "blood_surface.hpp"

#include <cstdint>
#include <vector>

namespace sw::render {

// One receiver triangle as the atlas rasterized it: world positions, atlas UVs in [0, 1].
struct AtlasTriangle {
    glm::vec3 position[3];
    glm::vec2 atlasUv[3];
};

struct SeamSearch {
    std::vector<sims::BloodSeamLink> links;
    uint32_t seamEdges = 0;     // shared edges whose two sides lie apart in the atlas
    uint32_t unjoinedEdges = 0; // of those, not along an atlas axis on both sides: left as walls
};

// `covered`: per texel of the width x height atlas, whether a receiver covers it (only
// covered texels are linked). Charts of different densities are linked one to one at the
// coarser side's texel count; the denser side's extra texels keep their grid neighbour
// across the edge, an uncovered texel with no flow, where blood stops as at a wall.
SeamSearch findSeams(const std::vector<AtlasTriangle>& triangles, uint32_t width, uint32_t height,
                     const std::vector<uint8_t>& covered);

} // namespace sw::render
