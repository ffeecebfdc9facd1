// Seams found in the receivers' geometry: a wall and the floor under it, the floor's chart
// turned by 90 degrees and placed apart in the atlas. Blood that runs down the wall must
// cross onto the floor, as the edge table makes it; without the table it stops at the
// wall's edge. Also: the level and the blood wall have their seams found (or none needed).
#include "blood_atlas.hpp"
#include "blood_scheme.hpp"
#include "fixed_point.hpp"
#include "scene.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <numeric>

namespace fs = std::filesystem;
using sw::render::BloodAtlas;

namespace {

constexpr uint32_t kAtlas = 64;
constexpr float kDensity = 10.0f; // texels per metre

sw::scene::Vertex vertex(glm::vec3 position, glm::vec3 normal, glm::vec2 atlasTexel) {
    sw::scene::Vertex v;
    v.position = position;
    v.normal = normal;
    v.atlasUv = atlasTexel / static_cast<float>(kAtlas);
    return v;
}

sw::scene::Primitive quad(std::array<sw::scene::Vertex, 4> corners) {
    sw::scene::Primitive p;
    p.vertices.assign(corners.begin(), corners.end());
    p.indices = {0, 1, 2, 0, 2, 3};
    p.material = 0;
    p.bounds = {glm::vec3(1e9f), glm::vec3(-1e9f)};
    for (const auto& v : p.vertices) {
        p.bounds.min = glm::min(p.bounds.min, v.position);
        p.bounds.max = glm::max(p.bounds.max, v.position);
    }
    return p;
}

// A 2 x 2 m wall (z = 0, facing +z) over a 2 x 1 m floor (y = 0, reaching to z = 1). The
// wall's chart: texels (2..22, 2..22), v down the wall. The floor's: turned, texels
// (40..50, 2..22), u along z away from the wall and v along x.
sw::scene::Scene wallOverTurnedFloor() {
    sw::scene::Scene scene;
    sw::scene::Material receiver;
    receiver.name = "receiver";
    receiver.bloodReceiver = true;
    scene.materials.push_back(receiver);
    sw::scene::Mesh mesh;
    const glm::vec3 front(0, 0, 1), up(0, 1, 0);
    mesh.primitives.push_back(quad({vertex({0, 0, 0}, front, {2, 22}), vertex({2, 0, 0}, front, {22, 22}),
                                    vertex({2, 2, 0}, front, {22, 2}), vertex({0, 2, 0}, front, {2, 2})}));
    mesh.primitives.push_back(quad({vertex({0, 0, 0}, up, {40, 2}), vertex({0, 0, 1}, up, {50, 2}),
                                    vertex({2, 0, 1}, up, {50, 22}), vertex({2, 0, 0}, up, {40, 22})}));
    scene.meshes.push_back(mesh);
    sw::scene::Node node;
    node.name = "wall and floor";
    node.mesh = 0;
    scene.nodes.push_back(node);
    scene.roots = {0};
    return scene;
}

uint32_t texel(uint32_t x, uint32_t y) { return y * kAtlas + x; }

double unitsIn(const std::vector<uint32_t>& steps, uint32_t x0, uint32_t x1, uint32_t y0, uint32_t y1) {
    uint64_t sum = 0;
    for (uint32_t y = y0; y < y1; ++y)
        for (uint32_t x = x0; x < x1; ++x) sum += steps[texel(x, y)];
    return static_cast<double>(sum) / sw::sims::kFixedOne;
}

// Blood across the wall's top rows, run for 8 s.
std::vector<uint32_t> runDownTheWall(const sw::sims::BloodSurface& surface) {
    std::vector<uint32_t> amounts(surface.texels(), 0);
    for (uint32_t y = 3; y < 6; ++y)
        for (uint32_t x = 4; x < 20; ++x) amounts[texel(x, y)] = sw::sims::toFixed(0.5);
    sw::sims::BloodParams params;
    params.gravityX = params.gravityY = 0.0f; // the atlas holds the gravity along each face
    params.speed = 30.0;
    params.threshold = 0.01;
    uint32_t substep = 0;
    for (int frame = 0; frame < 480; ++frame) sw::sims::advanceFixed(amounts, surface, params, 1.0 / 60, substep);
    return amounts;
}

TEST(BloodSeams, TheWallsBottomEdgeIsLinkedToTheTurnedFloorsFirstColumn) {
    const BloodAtlas atlas = sw::render::buildBloodAtlas(wallOverTurnedFloor(), kAtlas, kAtlas);
    EXPECT_EQ(atlas.seamEdges, 1u);
    EXPECT_EQ(atlas.unjoinedSeamEdges, 0u);
    ASSERT_EQ(atlas.surface.seams.size(), 20u) << "one link per texel along the 2 m edge";
    for (const auto& link : atlas.surface.seams) {
        // (x, 21) on the wall, its bottom side, faces (40, 2 + (x - 2)) on the floor, its first column's left side.
        const uint32_t wallX = link.a % kAtlas;
        EXPECT_EQ(link.a / kAtlas, 21u);
        EXPECT_EQ(link.sideA, sw::sims::BloodSide::PosY);
        EXPECT_EQ(link.b, texel(40, wallX));
        EXPECT_EQ(link.sideB, sw::sims::BloodSide::NegX);
    }
}

TEST(BloodSeams, BloodRunsDownTheWallAndOntoTheFloorOnlyThroughTheSeam) {
    const BloodAtlas atlas = sw::render::buildBloodAtlas(wallOverTurnedFloor(), kAtlas, kAtlas);
    const auto joined = runDownTheWall(atlas.surface);
    const double total = 3 * 16 * 0.5;
    EXPECT_NEAR(unitsIn(joined, 0, kAtlas, 0, kAtlas), total, 1e-6) << "mass exact";
    EXPECT_GT(unitsIn(joined, 40, 51, 0, kAtlas), 0.5 * total) << "most of it crossed onto the floor";
    EXPECT_EQ(unitsIn(joined, 0, 40, 22, kAtlas), 0.0) << "none ran past the wall's edge in the atlas";

    sw::sims::BloodSurface walled = atlas.surface;
    walled.seams.clear();
    const auto apart = runDownTheWall(walled);
    EXPECT_EQ(unitsIn(apart, 40, 51, 0, kAtlas), 0.0) << "without the edge table nothing reaches the floor";
    EXPECT_GT(unitsIn(apart, 0, 40, 21, 23), 0.5 * total) << "it stops at the wall's bottom edge";
}

// The shipped crate: its lid's chart is turned and apart from its front's; blood poured
// on the lid must run down the slope, over the seam and down the front.
TEST(BloodSeams, OnTheCrateBloodRunsDownTheLidAndOnDownTheFront) {
    const auto crate = sw::scene::loadGltf((fs::path(SW_SOURCE_DIR) / "assets" / "scenes" / "blood_crate.gltf").string());
    constexpr uint32_t kSize = 256;
    const BloodAtlas atlas = sw::render::buildBloodAtlas(crate, kSize, kSize);
    EXPECT_EQ(atlas.unjoinedSeamEdges, 0u);
    EXPECT_EQ(atlas.seamEdges, 4u) << "the lid's lower edge, in the grid's four cells";
    EXPECT_GE(atlas.surface.seams.size(), 70u) << "a link per texel along the 1.2 m edge at 64 texels per metre";
    // Lid chart: texels from (141, 13), u down the slope; front chart: from (13, 13), v down.
    std::vector<uint32_t> amounts(atlas.surface.texels(), 0);
    for (uint32_t y = 20; y < 80; ++y)
        for (uint32_t x = 160; x < 190; ++x) amounts[y * kSize + x] = sw::sims::toFixed(0.4);
    const uint64_t start = std::accumulate(amounts.begin(), amounts.end(), uint64_t{0});
    sw::sims::BloodParams params;
    params.gravityX = params.gravityY = 0.0f;
    params.speed = 30.0;
    params.threshold = 0.01;
    uint32_t substep = 0;
    for (int frame = 0; frame < 900; ++frame) sw::sims::advanceFixed(amounts, atlas.surface, params, 1.0 / 60, substep);
    EXPECT_EQ(std::accumulate(amounts.begin(), amounts.end(), uint64_t{0}), start) << "mass exact";
    uint64_t onFront = 0;
    for (uint32_t y = 0; y < 80; ++y)
        for (uint32_t x = 0; x < 100; ++x) onFront += amounts[y * kSize + x];
    const size_t lidTexel = 50 * kSize + 200;
    EXPECT_GT(onFront, start / 2) << "most of the blood crossed from the lid onto the front; the lid's flow is ("
                                  << atlas.surface.normals[2 * lidTexel] << ", " << atlas.surface.normals[2 * lidTexel + 1] << ")";
}

TEST(BloodSeams, TheShippedScenesChartsAreFoundJoinedOrApart) {
    // The blood wall lays its floor under its wall in the atlas: no seam to link.
    const auto wall = sw::scene::loadGltf((fs::path(SW_SOURCE_DIR) / "assets" / "scenes" / "blood_wall.gltf").string());
    EXPECT_EQ(sw::render::buildBloodAtlas(wall, 256, 256).seamEdges, 0u);
    // The level's rooms are charts of their own: every seam found is joined, none left as a wall.
    const auto level = sw::scene::loadGltf((fs::path(SW_SOURCE_DIR) / "assets" / "levels" / "prison_ship.gltf").string());
    const BloodAtlas atlas = sw::render::buildBloodAtlas(level, 512, 512);
    EXPECT_EQ(atlas.unjoinedSeamEdges, 0u);
    std::printf("prison ship: %u seam edges, %zu links\n", atlas.seamEdges, atlas.surface.seams.size());
}

} // namespace
