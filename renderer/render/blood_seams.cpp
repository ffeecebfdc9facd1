#include "blood_seams.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

namespace sw::render {
namespace {

// World positions that the same vertex has in two primitives agree to well under this.
constexpr float kWeldMetres = 1e-4f;
// Atlas positions closer than this (texels) are the same: the edge is inside one chart.
constexpr float kSameTexels = 0.25f;

using WeldedPoint = std::array<int64_t, 3>;

WeldedPoint weld(glm::vec3 p) {
    return {std::llround(p.x / kWeldMetres), std::llround(p.y / kWeldMetres), std::llround(p.z / kWeldMetres)};
}

// One side of a shared edge: its end points in texels, ordered as the edge's key orders
// them, and a point inside its triangle (the third vertex) to tell inside from outside.
struct EdgeSide {
    glm::vec2 from, to, inside;
};

// The texels along one side of a seam edge that lies along an atlas axis: the row or
// column just inside it, `count` of them at evenly spaced points from `from` to `to`,
// and the side of those texels that faces out across the edge.
bool texelsInside(const EdgeSide& edge, uint32_t count, uint32_t width, uint32_t height, std::vector<uint32_t>& texels,
                  sims::BloodSide& outward) {
    const glm::vec2 d = edge.to - edge.from;
    const bool horizontal = std::abs(d.y) < kSameTexels; // constant v: a row of texels
    const bool vertical = std::abs(d.x) < kSameTexels;
    if (horizontal == vertical) return false;              // diagonal (or degenerate)
    const float line = horizontal ? edge.from.y : edge.from.x;
    const float inside = horizontal ? edge.inside.y : edge.inside.x;
    // The first row (column) of texel centres on the inside of the line, or on it (the
    // rasterizer covers a centre on a triangle's edge).
    const auto across = static_cast<int64_t>(inside > line ? std::ceil(line - 0.5f) : std::floor(line - 0.5f));
    outward = horizontal ? (inside > line ? sims::BloodSide::NegY : sims::BloodSide::PosY)
                         : (inside > line ? sims::BloodSide::NegX : sims::BloodSide::PosX);
    texels.clear();
    for (uint32_t k = 0; k < count; ++k) {
        const glm::vec2 p = edge.from + d * ((static_cast<float>(k) + 0.5f) / static_cast<float>(count));
        const auto along = static_cast<int64_t>(std::floor(horizontal ? p.x : p.y));
        const int64_t x = horizontal ? along : across, y = horizontal ? across : along;
        if (x < 0 || y < 0 || x >= width || y >= height) return false;
        texels.push_back(static_cast<uint32_t>(y) * width + static_cast<uint32_t>(x));
    }
    return true;
}

uint32_t texelsAlong(const EdgeSide& edge) {
    const glm::vec2 d = edge.to - edge.from;
    return static_cast<uint32_t>(std::lround(std::max(std::abs(d.x), std::abs(d.y))));
}

} // namespace

SeamSearch findSeams(const std::vector<AtlasTriangle>& triangles, uint32_t width, uint32_t height,
                     const std::vector<uint8_t>& covered) {
    const glm::vec2 size(static_cast<float>(width), static_cast<float>(height));
    std::map<std::pair<WeldedPoint, WeldedPoint>, std::vector<EdgeSide>> edges;
    for (const AtlasTriangle& t : triangles) {
        for (int e = 0; e < 3; ++e) {
            const int a = e, b = (e + 1) % 3, c = (e + 2) % 3;
            WeldedPoint pa = weld(t.position[a]), pb = weld(t.position[b]);
            glm::vec2 ua = t.atlasUv[a] * size, ub = t.atlasUv[b] * size;
            if (pb < pa) {
                std::swap(pa, pb);
                std::swap(ua, ub);
            }
            edges[{pa, pb}].push_back({ua, ub, t.atlasUv[c] * size});
        }
    }
    SeamSearch search;
    std::set<std::pair<uint32_t, sims::BloodSide>> joined; // a texel side takes one link
    std::vector<uint32_t> texelsA, texelsB;
    for (const auto& [key, sides] : edges) {
        if (sides.size() != 2) continue; // a border of the receivers, or a non-manifold edge: a wall
        const EdgeSide &a = sides[0], &b = sides[1];
        if (glm::distance(a.from, b.from) < kSameTexels && glm::distance(a.to, b.to) < kSameTexels) continue; // one chart
        ++search.seamEdges;
        const uint32_t count = std::min(texelsAlong(a), texelsAlong(b));
        sims::BloodSide outA{}, outB{};
        if (count == 0 || !texelsInside(a, count, width, height, texelsA, outA) ||
            !texelsInside(b, count, width, height, texelsB, outB)) {
            ++search.unjoinedEdges;
            continue;
        }
        for (uint32_t k = 0; k < count; ++k) {
            const uint32_t ta = texelsA[k], tb = texelsB[k];
            if (!covered[ta] || !covered[tb] || (ta == tb && outA == outB)) continue;
            if (joined.count({ta, outA}) || joined.count({tb, outB})) continue;
            joined.insert({ta, outA});
            joined.insert({tb, outB});
            search.links.push_back({ta, outA, tb, outB});
        }
    }
    return search;
}

} // namespace sw::render
