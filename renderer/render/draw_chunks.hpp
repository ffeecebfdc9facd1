#pragma once
// Large static primitives become several draws: their triangles grouped by the cell of a
// grid, in the primitive's own space (its units, so a scaled node's cells scale with it),
// that holds each triangle's centroid. A draw's
// bounds then fit what it covers, so frustum culling and the lights that reach a draw
// (light_sets.hpp) are decided per cell, not per room: on the level, 8 m cells take the
// point lights a lit pixel evaluates from 3.6 to 2.3 on average.
#include "scene.hpp"

#include <span>
#include <vector>

namespace sw::render {

// The grid's cell edge in metres (the level's point lights reach 8 to 16 m).
inline constexpr float kDrawChunkSize = 8.0f;

struct IndexChunk {
    uint32_t firstIndex = 0; // into the reordered indices
    uint32_t indexCount = 0;
    scene::Bounds bounds;    // of the chunk's vertices, in the primitive's space
};

// Reorders `indices` (a triangle list into `vertices`) so each cell's triangles are
// contiguous, cells in a fixed order, triangles in their original order within a cell,
// and returns the chunks. A primitive no larger than one cell is one chunk.
std::vector<IndexChunk> chunkTriangles(std::span<const scene::Vertex> vertices, std::vector<uint32_t>& indices,
                                       float cellSize = kDrawChunkSize);

} // namespace sw::render
