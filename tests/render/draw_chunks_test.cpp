// Large static primitives split into draws per grid cell (draw_chunks.hpp): every
// triangle kept exactly once, each chunk's bounds holding its triangles, and a small
// primitive left whole.
#include "draw_chunks.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

using namespace sw::render;
using sw::scene::Vertex;

namespace {

// A strip of `quads` unit quads along x, two triangles each.
void strip(uint32_t quads, std::vector<Vertex>& vertices, std::vector<uint32_t>& indices) {
    for (uint32_t q = 0; q <= quads; ++q)
        for (float y : {0.0f, 1.0f}) {
            Vertex v{};
            v.position = {static_cast<float>(q), y, 0.0f};
            vertices.push_back(v);
        }
    for (uint32_t q = 0; q < quads; ++q) {
        const uint32_t a = 2 * q, b = a + 1, c = a + 2, d = a + 3;
        indices.insert(indices.end(), {a, c, b, b, c, d});
    }
}

std::multiset<std::multiset<uint32_t>> triangles(const std::vector<uint32_t>& indices) {
    std::multiset<std::multiset<uint32_t>> set;
    for (size_t t = 0; t < indices.size(); t += 3) set.insert({indices[t], indices[t + 1], indices[t + 2]});
    return set;
}

} // namespace

TEST(DrawChunks, ALongStripSplitsIntoCellsThatKeepEveryTriangleOnce) {
    std::vector<Vertex> vertices;
    std::vector<uint32_t> indices;
    strip(20, vertices, indices);
    const auto before = triangles(indices);
    const std::vector<IndexChunk> chunks = chunkTriangles(vertices, indices, 8.0f);
    ASSERT_EQ(chunks.size(), 3u) << "20 m in 8 m cells";
    EXPECT_EQ(triangles(indices), before) << "the same triangles, reordered";
    uint32_t next = 0;
    for (const IndexChunk& chunk : chunks) {
        EXPECT_EQ(chunk.firstIndex, next) << "chunks tile the index list";
        next += chunk.indexCount;
        for (uint32_t i = chunk.firstIndex; i < chunk.firstIndex + chunk.indexCount; ++i) {
            const glm::vec3 p = vertices[indices[i]].position;
            EXPECT_TRUE(glm::all(glm::greaterThanEqual(p, chunk.bounds.min)) && glm::all(glm::lessThanEqual(p, chunk.bounds.max)));
        }
        EXPECT_LE(chunk.bounds.max.x - chunk.bounds.min.x, 9.0f) << "a cell and the triangles that stick out of it";
    }
    EXPECT_EQ(next, indices.size());
    EXPECT_EQ(chunks[0].bounds.min.x, 0.0f);
    EXPECT_EQ(chunks[2].bounds.max.x, 20.0f);
}

TEST(DrawChunks, APrimitiveWithinOneCellStaysOneDraw) {
    std::vector<Vertex> vertices;
    std::vector<uint32_t> indices;
    strip(8, vertices, indices);
    const auto original = indices;
    const std::vector<IndexChunk> chunks = chunkTriangles(vertices, indices, 8.0f);
    ASSERT_EQ(chunks.size(), 1u);
    EXPECT_EQ(indices, original);
    EXPECT_EQ(chunks[0].indexCount, original.size());
    std::vector<uint32_t> none;
    EXPECT_TRUE(chunkTriangles(vertices, none, 8.0f).empty());
}
