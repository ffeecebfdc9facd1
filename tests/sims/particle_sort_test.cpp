// ps3.0's back-to-front sort on the GPU: for any alive count, the billboards come out in
// exactly the order of a CPU sort of the same keys (view depth, far first, ties by alive
// index), and the network's size follows the pool's capacity.
#include "particle_gpu_fixture.hpp"
#include "particle_pass.hpp"

#include "barrier.hpp"
#include "commands.hpp"

#include <cstring>

namespace sw::sims::testing {
namespace {

TEST(ParticleSortSchedule, OneBlockPassThenAStepPerDistanceAndAMergePerLength) {
    EXPECT_EQ(render::sortSchedule(1).size(), 1u);
    EXPECT_EQ(render::sortSchedule(SW_PARTICLE_SORT_BLOCK).size(), 1u);
    // 2048: one step of distance 1024 and a merge; 4096: two steps and a merge.
    EXPECT_EQ(render::sortSchedule(2 * SW_PARTICLE_SORT_BLOCK).size(), 3u);
    EXPECT_EQ(render::sortSchedule(4 * SW_PARTICLE_SORT_BLOCK + 1).size(), 10u); // padded to 8192
    EXPECT_EQ(render::sortSchedule(1u << 15).size(), 21u);
    const auto schedule = render::sortSchedule(1u << 15);
    EXPECT_EQ(schedule.back().kind, render::SortDispatch::Kind::Block);
    EXPECT_EQ(schedule.back().k, 1u << 15);
}

// The sort key as particle_sort_block.comp makes it.
uint32_t farFirstKey(const gpu::Particle& p, std::array<float, 3> eye, std::array<float, 3> forward) {
    const float depth = (p.px - eye[0]) * forward[0] + (p.py - eye[1]) * forward[1] + (p.pz - eye[2]) * forward[2];
    uint32_t bits = 0;
    std::memcpy(&bits, &depth, sizeof bits);
    const uint32_t ordered = (bits & 0x80000000u) ? ~bits : bits | 0x80000000u;
    return ~ordered;
}

class ParticleSortTest : public ParticleGpuTest, public ::testing::WithParamInterface<uint32_t> {};

TEST_P(ParticleSortTest, BillboardsComeOutFarthestFirstAsACpuSortOrdersThem) {
    constexpr uint32_t kCapacity = 1u << 14;
    const uint32_t count = GetParam();
    GpuParticles pool(*context, kCapacity);
    gpu::ParticleEmitter e = basicEmitter({0.5f, -0.25f, 2.0f}, 0.0f, 10.0f, 3);
    e.coneCos = -1.0f; // every direction
    e.speedMin = 0.5f;
    e.speedMax = 3.0f;
    pool.advance(6, 1.0f / 60.0f, burstAtStart(e, count));
    const std::vector<gpu::Particle> alive = pool.aliveParticles();
    ASSERT_EQ(alive.size(), count);

    render::ShaderLibrary shaders(context->device(), render::sourceRoot() / "shaders", shader::SpirvCache::defaultDirectory());
    render::ParticlePass pass(*context, shaders, tiers::Tier::PS30, VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_D32_SFLOAT, pool);
    render::ParticleCamera camera;
    camera.eye = {1.0f, 2.0f, -3.0f};
    const float length = std::sqrt(0.3f * 0.3f + 0.2f * 0.2f + 0.9f * 0.9f);
    camera.forward = {0.3f / length, -0.2f / length, 0.9f / length};

    const VkDeviceSize bytes = VkDeviceSize{kCapacity} * sizeof(gpu::ParticleInstance);
    vk::GpuBuffer readback(context->device(), context->allocator(), bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                           vk::MemoryUse::HostReadback, "sorted instances readback");
    vk::OneShotCommands commands(context->device());
    commands.run([&](VkCommandBuffer cmd) {
        pass.recordPrepare(cmd, camera);
        vk::memoryBarrier(context->device(), cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_WRITE_BIT,
                          VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
        const VkBufferCopy region{0, 0, bytes};
        vkCmdCopyBuffer(cmd, pass.instanceBuffer(), readback.get(), 1, &region);
        vk::memoryBarrier(context->device(), cmd, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                          VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
    });
    readback.invalidate(context->device());
    std::vector<gpu::ParticleInstance> instances(count);
    if (count > 0) std::memcpy(instances.data(), readback.mapped(), count * sizeof(gpu::ParticleInstance));

    std::vector<std::pair<uint32_t, uint32_t>> expected;
    for (uint32_t i = 0; i < count; ++i) expected.push_back({farFirstKey(alive[i], camera.eye, camera.forward), i});
    std::sort(expected.begin(), expected.end());
    uint32_t misplaced = 0;
    for (uint32_t i = 0; i < count; ++i) {
        const gpu::Particle& p = alive[expected[i].second];
        if (instances[i].x != p.px || instances[i].y != p.py || instances[i].z != p.pz) ++misplaced;
    }
    EXPECT_EQ(misplaced, 0u) << "of " << count;
    // And the order is what matters on screen: never nearer before farther.
    for (uint32_t i = 1; i < count; ++i) {
        const auto depth = [&](const gpu::ParticleInstance& b) {
            return (b.x - camera.eye[0]) * camera.forward[0] + (b.y - camera.eye[1]) * camera.forward[1] +
                   (b.z - camera.eye[2]) * camera.forward[2];
        };
        ASSERT_GE(depth(instances[i - 1]), depth(instances[i])) << "at " << i;
    }
}

// A frame with many alive, then one with a single one left: the expand must read this
// frame's order, not the order the last sort left in the buffer.
TEST_F(ParticleGpuTest, TheLastParticleAliveIsDrawnWhereItIs) {
    GpuParticles pool(*context, 1024);
    gpu::ParticleEmitter lasting = basicEmitter({0.25f, 0.5f, 0.5f}, 0.0f, 10.0f, 5); // nearest: sorted last
    gpu::ParticleEmitter brief = basicEmitter({0, 0, 5}, 2.0f, 0.03f, 6);
    brief.coneCos = -1.0f;
    pool.advance(1, 1.0f / 60.0f, [&](uint32_t step) {
        gpu::ParticleEmitter a = lasting, b = brief;
        a.requested = step == 0 ? 1 : 0;
        b.requested = step == 0 ? 499 : 0;
        return std::vector<gpu::ParticleEmitter>{b, a}; // the lasting one is emitted last
    });
    render::ShaderLibrary shaders(context->device(), render::sourceRoot() / "shaders", shader::SpirvCache::defaultDirectory());
    render::ParticlePass pass(*context, shaders, tiers::Tier::PS30, VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_D32_SFLOAT, pool);
    const render::ParticleCamera camera;
    vk::GpuBuffer readback(context->device(), context->allocator(), sizeof(gpu::ParticleInstance),
                           VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::HostReadback, "first instance readback");
    const auto prepareAndReadFirst = [&] {
        vk::OneShotCommands commands(context->device());
        commands.run([&](VkCommandBuffer cmd) {
            pass.recordPrepare(cmd, camera);
            vk::memoryBarrier(context->device(), cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_WRITE_BIT,
                              VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
            const VkBufferCopy region{0, 0, sizeof(gpu::ParticleInstance)};
            vkCmdCopyBuffer(cmd, pass.instanceBuffer(), readback.get(), 1, &region);
            vk::memoryBarrier(context->device(), cmd, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                              VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
        });
        readback.invalidate(context->device());
        gpu::ParticleInstance first{};
        std::memcpy(&first, readback.mapped(), sizeof first);
        return first;
    };
    prepareAndReadFirst(); // 500 alive: the order buffer now holds their permutation
    pool.advance(6, 1.0f / 60.0f, burstAtStart(brief, 0)); // the brief ones die
    const std::vector<gpu::Particle> alive = pool.aliveParticles();
    ASSERT_EQ(alive.size(), 1u);
    const gpu::ParticleInstance drawn = prepareAndReadFirst();
    EXPECT_EQ(drawn.x, alive[0].px);
    EXPECT_EQ(drawn.y, alive[0].py);
    EXPECT_EQ(drawn.z, alive[0].pz);
}

// None, one, a block or less, just over a block, several blocks, the whole pool.
INSTANTIATE_TEST_SUITE_P(AliveCounts, ParticleSortTest, ::testing::Values(0u, 1u, 2u, 100u, 1000u, 1025u, 5000u, 1u << 14));

} // namespace
} // namespace sw::sims::testing
