// Large static primitives split into draws per grid cell (draw_chunks.hpp): every
// triangle kept exactly once, each chunk's bounds holding its triangles, a small
// primitive left whole, and on the level each cell inside the surface it is part of.
#include "draw_chunks.hpp"
#include "gpu_scene.hpp"
#include "test_gpu.hpp"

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

TEST(DrawChunks, TheLevelsRoomsAreDrawnPerCellInsideTheirSurfaces) {
    sw::render::test::TestGpu gpu;
    const sw::scene::Scene scene = sw::scene::loadGltf(std::string(SW_SOURCE_DIR) + "/assets/levels/prison_ship.gltf");
    const SceneLayouts layouts(gpu.context);
    const GpuScene gpuScene(gpu.context, layouts, scene, 2);
    size_t instances = 0, indices = 0;
    for (const auto& node : scene.nodes) {
        if (node.mesh < 0) continue;
        for (const auto& primitive : scene.meshes[static_cast<size_t>(node.mesh)].primitives) {
            instances += 1;
            indices += primitive.indices.size();
        }
    }
    size_t drawn = 0;
    for (const Draw& draw : gpuScene.draws()) {
        drawn += draw.indexCount;
        EXPECT_TRUE(glm::all(glm::greaterThanEqual(draw.worldBounds.min, draw.surfaceWorldBounds.min - 1e-4f)) &&
                    glm::all(glm::lessThanEqual(draw.worldBounds.max, draw.surfaceWorldBounds.max + 1e-4f)))
            << "a cell lies inside its surface";
        const glm::vec3 extent = draw.localBounds.max - draw.localBounds.min;
        EXPECT_LE(std::max({extent.x, extent.y, extent.z}), 2.0f * kDrawChunkSize) << "a cell and what sticks out of it";
    }
    EXPECT_EQ(drawn, indices) << "every triangle of every instance drawn once";
    EXPECT_GT(gpuScene.draws().size(), 3 * instances) << "the 33 m rooms come in cells";
    EXPECT_EQ(gpu.context.validationMessages(), 0);
}

// A node moved in place keeps its draws' bounds, the swing of swaying vertices included.
TEST(DrawChunks, MovingANodeKeepsItsSwayingDrawsBounds) {
    sw::render::test::TestGpu gpu;
    const sw::scene::Scene scene = sw::scene::loadGltf(std::string(SW_SOURCE_DIR) + "/assets/scenes/sway_banners.gltf");
    const SceneLayouts layouts(gpu.context);
    GpuScene gpuScene(gpu.context, layouts, scene, 2);
    const std::vector<Draw> before = gpuScene.draws();
    ASSERT_TRUE(std::any_of(before.begin(), before.end(), [](const Draw& d) { return d.swayAmplitude > 0.0f; }));
    for (size_t node = 0; node < scene.nodes.size(); ++node)
        if (scene.nodes[node].mesh >= 0) gpuScene.setNodeWorld(static_cast<int>(node), scene.nodes[node].world);
    for (size_t i = 0; i < before.size(); ++i) {
        const Draw& after = gpuScene.draws()[i];
        EXPECT_NEAR(glm::distance(after.worldBounds.min, before[i].worldBounds.min), 0.0f, 1e-5f) << "draw " << i;
        EXPECT_NEAR(glm::distance(after.worldBounds.max, before[i].worldBounds.max), 0.0f, 1e-5f) << "draw " << i;
    }
}
