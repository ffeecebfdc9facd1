#include "sort_bench.hpp"

#include "json_line.hpp"

#include "particle_emitters.hpp"
#include "particle_pass.hpp"

#include "barrier.hpp"
#include "commands.hpp"
#include "gpu_timer.hpp"

#include <algorithm>
#include <bit>
#include <cstdio>
#include <cstring>

namespace sw::bench {
namespace {

constexpr uint32_t kTimedSorts = 9;

// Particles in every direction from one point, spread over a few steps: distinct depths.
void fill(sims::GpuParticles& pool, uint32_t count) {
    sims::gpu::ParticleEmitter e = sims::basicEmitter({0, 0, 5}, 0, 100, 11);
    e.coneCos = -1;
    e.speedMin = 0.5f;
    e.speedMax = 4;
    pool.advance(4, 1.0f / 60.0f, [&](uint32_t step) {
        sims::gpu::ParticleEmitter emitter = e;
        emitter.requested = step == 0 ? count : 0;
        return std::vector<sims::gpu::ParticleEmitter>{emitter};
    });
}

// The network's dispatches that get workgroups at `alive` (as particle_sort_args.comp decides).
uint32_t dispatchesRun(uint32_t capacity, uint32_t alive) {
    if (alive == 0) return 0;
    const uint32_t padded = std::max(SW_PARTICLE_SORT_BLOCK, std::bit_ceil(std::max(alive, 2u)));
    uint32_t run = 0;
    for (const auto& dispatch : render::sortSchedule(capacity)) run += std::max(dispatch.k, SW_PARTICLE_SORT_BLOCK) <= padded;
    return run;
}

} // namespace

std::vector<SortSetting> sortSettings(bool quick) {
    if (quick) return {{1u << 14, 100}, {1u << 14, 5000}};
    std::vector<SortSetting> settings;
    for (uint32_t alive : {0u, 100u, 1000u, 10000u, 65536u}) settings.push_back({1u << 16, alive});
    settings.push_back({1u << 20, 1000});
    settings.push_back({1u << 20, 1u << 20});
    return settings;
}

SortResult runSortSetting(vk::Context& context, const SortSetting& setting) {
    const auto& device = context.device();
    sims::GpuParticles pool(context, setting.capacity);
    fill(pool, setting.alive);
    render::ParticleSort sort(context, pool);
    vk::GpuTimer timer(device, "sort bench");
    std::vector<double> times;
    const std::array<float, 3> eye{0, 0, 0}, forward{0, 0, 1};
    for (uint32_t run = 0; run < kTimedSorts; ++run) {
        vk::OneShotCommands commands(device);
        commands.run([&](VkCommandBuffer cmd) {
            timer.reset(cmd);
            timer.begin(cmd, "sort");
            sort.record(cmd, eye, forward);
            timer.end(cmd);
        });
        times.push_back(timer.read().at(0).milliseconds);
    }
    std::nth_element(times.begin(), times.begin() + times.size() / 2, times.end());

    // Check what was timed: the keys come out ascending (far to near).
    SortResult result{times[times.size() / 2], static_cast<uint32_t>(sort.dispatchCount()),
                      dispatchesRun(setting.capacity, setting.alive), true};
    if (setting.alive > 1) {
        const VkDeviceSize bytes = VkDeviceSize{setting.alive} * sizeof(sims::gpu::ParticleSortPair);
        vk::GpuBuffer readback(device, context.allocator(), bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                               vk::MemoryUse::HostReadback, "sort bench readback");
        vk::OneShotCommands commands(device);
        commands.run([&](VkCommandBuffer cmd) {
            const VkBufferCopy region{0, 0, bytes};
            vkCmdCopyBuffer(cmd, sort.order(), readback.get(), 1, &region);
            vk::memoryBarrier(device, cmd, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                              VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
        });
        readback.invalidate(device);
        std::vector<sims::gpu::ParticleSortPair> pairs(setting.alive);
        std::memcpy(pairs.data(), readback.mapped(), bytes);
        result.ordered = std::is_sorted(pairs.begin(), pairs.end(), [](const auto& a, const auto& b) { return a.key < b.key; });
    }
    return result;
}

std::string sortJson(const SortSetting& setting, const SortResult& result) {
    return JsonLine()
        .add("capacity", static_cast<long long>(setting.capacity))
        .add("alive", static_cast<long long>(setting.alive))
        .add("ms_per_sort", result.msPerSort)
        .add("dispatches", static_cast<long long>(result.dispatches))
        .add("dispatches_run", static_cast<long long>(result.dispatchesRun))
        .addBool("ordered", result.ordered)
        .str();
}

std::string sortTableHeader() { return "capacity    alive  ms/sort  dispatches run/recorded  ordered"; }

std::string sortTableRow(const SortSetting& setting, const SortResult& result) {
    char line[160];
    std::snprintf(line, sizeof line, "%8u %8u %8.3f  %10u/%-8u  %s", setting.capacity, setting.alive, result.msPerSort,
                  result.dispatchesRun, result.dispatches, result.ordered ? "yes" : "NO");
    return line;
}

} // namespace sw::bench
