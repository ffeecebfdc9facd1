#include "draw_chunks.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace sw::render {
namespace {

scene::Bounds boundsOf(std::span<const scene::Vertex> vertices, std::span<const uint32_t> indices) {
    scene::Bounds bounds{vertices[indices.front()].position, vertices[indices.front()].position};
    for (uint32_t index : indices) {
        bounds.min = glm::min(bounds.min, vertices[index].position);
        bounds.max = glm::max(bounds.max, vertices[index].position);
    }
    return bounds;
}

} // namespace

std::vector<IndexChunk> chunkTriangles(std::span<const scene::Vertex> vertices, std::vector<uint32_t>& indices, float cellSize) {
    if (indices.empty()) return {};
    const scene::Bounds whole = boundsOf(vertices, indices);
    const glm::vec3 extent = whole.max - whole.min;
    if (std::max({extent.x, extent.y, extent.z}) <= cellSize)
        return {{0, static_cast<uint32_t>(indices.size()), whole}};
    // Cells keyed in (x, y, z) order: a map keeps the order, and so the draws, reproducible.
    std::map<std::tuple<int, int, int>, std::vector<uint32_t>> cells;
    for (size_t t = 0; t + 2 < indices.size(); t += 3) {
        const glm::vec3 centroid =
            (vertices[indices[t]].position + vertices[indices[t + 1]].position + vertices[indices[t + 2]].position) / 3.0f;
        const glm::vec3 cell = glm::floor((centroid - whole.min) / cellSize);
        // In range by construction; a NaN position (or an absurd extent) lands in cell 0.
        const auto index = [](float c) { return c >= 0.0f && c < 1.0e6f ? static_cast<int>(c) : 0; };
        auto& triangles = cells[{index(cell.x), index(cell.y), index(cell.z)}];
        triangles.insert(triangles.end(), indices.begin() + static_cast<std::ptrdiff_t>(t),
                         indices.begin() + static_cast<std::ptrdiff_t>(t + 3));
    }
    std::vector<IndexChunk> chunks;
    std::vector<uint32_t> reordered;
    reordered.reserve(indices.size());
    for (const auto& [cell, triangles] : cells) {
        chunks.push_back({static_cast<uint32_t>(reordered.size()), static_cast<uint32_t>(triangles.size()),
                          boundsOf(vertices, triangles)});
        reordered.insert(reordered.end(), triangles.begin(), triangles.end());
    }
    indices = std::move(reordered);
    return chunks;
}

} // namespace sw::render
