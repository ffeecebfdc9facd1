// Seams: two charts that meet in the world but not in the atlas, joined by the edge table
// (seam_table.hpp). Blood runs down one chart, crosses the seam turned by 90 degrees, and
// runs on along the other; mass stays exact, the GPU equals the CPU model bit for bit, and
// the tiles across the seam are dispatched although they do not touch in the grid.
#include "blood_gpu_fixture.hpp"
#include "blood_scheme.hpp"
#include "seam_table.hpp"

#include <numeric>
#include <stdexcept>

using namespace sw::sims;
using sw::sims::testing::BloodGpuTest;
using sw::sims::testing::quantised;

namespace {

constexpr uint32_t kWidth = 80, kHeight = 32;
constexpr uint32_t kWallColumns = 30; // the wall chart: columns 0..29, blood runs down (+y)
constexpr uint32_t kFloorColumn = 50; // the floor chart: columns 50.., blood runs away from the seam (+x)

// The wall's bottom row meets the floor's first column: texel (x, 31) faces (50, x). The
// tiles on either side are two tiles apart in the grid: only the seam joins them.
BloodSurface wallAndTurnedFloor() {
    BloodSurface surface(kWidth, kHeight);
    for (uint32_t y = 0; y < kHeight; ++y) {
        for (uint32_t x = 0; x < kWidth; ++x) {
            float* n = &surface.normals[2 * (size_t{y} * kWidth + x)];
            if (x < kWallColumns) n[1] = 1.0f;  // down the wall
            if (x >= kFloorColumn) n[0] = 0.6f; // slowly along the floor
        }
    }
    for (uint32_t x = 0; x < kWallColumns; ++x)
        surface.seams.push_back({(kHeight - 1) * kWidth + x, BloodSide::PosY, x * kWidth + kFloorColumn, BloodSide::NegX});
    return surface;
}

std::vector<double> bloodHighOnTheWall() {
    std::vector<double> units(size_t{kWidth} * kHeight, 0.0);
    for (uint32_t y = 2; y < 6; ++y)
        for (uint32_t x = 3; x < 14; ++x) units[size_t{y} * kWidth + x] = 0.8; // in the first tile column only
    return units;
}

// The surface holds all the flow: no push gravity.
BloodParams surfaceFlowOnly() {
    BloodParams params;
    params.gravityX = params.gravityY = 0.0f;
    params.threshold = 0.01;
    return params;
}

uint64_t total(const std::vector<uint32_t>& steps) { return std::accumulate(steps.begin(), steps.end(), uint64_t{0}); }

uint64_t onTheFloor(const std::vector<uint32_t>& steps) {
    uint64_t sum = 0;
    for (uint32_t y = 0; y < kHeight; ++y)
        for (uint32_t x = kFloorColumn; x < kWidth; ++x) sum += steps[size_t{y} * kWidth + x];
    return sum;
}

TEST(BloodSeamTable, ALinkWorksBothWaysAndClosesTheSidesItBypasses) {
    const BloodSurface surface = wallAndTurnedFloor();
    const BloodSeamTable table = buildSeamTable(surface);
    uint32_t neighbour = 0;
    BloodSide back{};
    const uint32_t wallTexel = (kHeight - 1) * kWidth + 7, floorTexel = 7 * kWidth + kFloorColumn;
    ASSERT_TRUE(neighbourAcross(surface, table, wallTexel, BloodSide::PosY, neighbour, back));
    EXPECT_EQ(neighbour, floorTexel);
    EXPECT_EQ(back, BloodSide::NegX);
    ASSERT_TRUE(neighbourAcross(surface, table, floorTexel, BloodSide::NegX, neighbour, back));
    EXPECT_EQ(neighbour, wallTexel);
    EXPECT_EQ(back, BloodSide::PosY);
    // The gutter texel left of the floor's first column no longer reaches it.
    EXPECT_FALSE(neighbourAcross(surface, table, floorTexel - 1, BloodSide::PosX, neighbour, back));
    // Elsewhere the grid is as it was.
    ASSERT_TRUE(neighbourAcross(surface, table, wallTexel, BloodSide::NegY, neighbour, back));
    EXPECT_EQ(neighbour, wallTexel - kWidth);
    EXPECT_EQ(back, BloodSide::PosY);
    EXPECT_FALSE(neighbourAcross(surface, table, 0, BloodSide::NegX, neighbour, back)) << "the grid's edge is a wall";
    // Wall tile (0,1) is joined to floor tile (3,0), which is not its grid neighbour.
    const uint32_t tilesX = surface.tilesX();
    const uint32_t* joined = &table.tileSeams[4 * (1 * tilesX + 0)];
    EXPECT_NE(std::find(joined, joined + 4, 0 * tilesX + 3 + 1), joined + 4);
}

TEST(BloodSeamTable, BrokenLinksAreRefusedByName) {
    BloodSurface surface(16, 16);
    surface.seams = {{0, BloodSide::NegX, 300, BloodSide::PosX}};
    EXPECT_THROW(buildSeamTable(surface), std::invalid_argument) << "a texel outside the grid";
    surface.seams = {{0, BloodSide::NegX, 0, BloodSide::NegX}};
    EXPECT_THROW(buildSeamTable(surface), std::invalid_argument) << "a side joined to itself";
    surface.seams = {{0, BloodSide::NegX, 17, BloodSide::PosX}, {0, BloodSide::NegX, 33, BloodSide::PosX}};
    try {
        buildSeamTable(surface);
        ADD_FAILURE() << "a side joined twice was accepted";
    } catch (const std::invalid_argument& error) {
        EXPECT_NE(std::string(error.what()).find("joined twice"), std::string::npos) << error.what();
    }
}

TEST(BloodSeamCpu, BloodCrossesTheSeamAndMassStaysExact) {
    const BloodSurface surface = wallAndTurnedFloor();
    const auto start = quantised(bloodHighOnTheWall());
    const BloodParams params = surfaceFlowOnly();
    std::vector<uint32_t> amounts = start;
    uint32_t substep = 0;
    for (int i = 0; i < 240; ++i) advanceFixed(amounts, surface, params, 1.0 / 60, substep);
    EXPECT_EQ(total(amounts), total(start));
    EXPECT_GT(onTheFloor(amounts), total(start) / 2) << "most of the blood ran down the wall and onto the floor";
    // Nothing reached the gutter: the seam took it, the gutter's sides are walls.
    for (uint32_t y = 0; y < kHeight; ++y)
        for (uint32_t x = kWallColumns; x < kFloorColumn; ++x) EXPECT_EQ(amounts[size_t{y} * kWidth + x], 0u) << x << "," << y;
}

TEST_F(BloodGpuTest, AcrossASeamTheGpuEqualsTheCpuModelBitForBit) {
    const BloodSurface surface = wallAndTurnedFloor();
    const auto start = bloodHighOnTheWall();
    const BloodParams params = surfaceFlowOnly();
    const auto gpu = sw::sims::testing::fixedOnGpu(*context, surface, start, params, 1.0 / 60, 240);
    EXPECT_EQ(total(gpu), total(quantised(start))) << "mass exact on the GPU too";
    EXPECT_GT(onTheFloor(gpu), 0u);
    EXPECT_EQ(gpu, sw::sims::testing::fixedOnCpu(surface, start, params, 1.0 / 60, 240)) << "active tiles across the seam were dispatched, and each side's inflow taken as on the CPU";
}

TEST_F(BloodGpuTest, AcrossASeamFp32EqualsTheCpuModelBitForBit) {
    const BloodSurface surface = wallAndTurnedFloor();
    const auto start = bloodHighOnTheWall();
    const BloodParams params = surfaceFlowOnly();
    std::vector<float> cpu(start.begin(), start.end());
    for (int i = 0; i < 120; ++i) advanceFp32(cpu, surface, params, 1.0 / 60);
    GpuBlood blood(*context, surface, BloodStorage::Fp32);
    blood.setAmounts(start);
    blood.advance(1.0 / 60, params, 120);
    const auto gpu = blood.amountsInUnits();
    ASSERT_EQ(gpu.size(), cpu.size());
    size_t different = 0;
    for (size_t i = 0; i < cpu.size(); ++i) different += static_cast<float>(gpu[i]) != cpu[i];
    EXPECT_EQ(different, 0u) << "the inflows summed in the same side order on both";
}

} // namespace
