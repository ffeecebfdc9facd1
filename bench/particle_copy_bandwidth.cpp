#include "particle_copy_bandwidth.hpp"

#include "barrier.hpp"
#include "commands.hpp"
#include "compute_pipeline.hpp"
#include "context.hpp"
#include "gpu_timer.hpp"
#include "resources.hpp"

namespace sw::bench {

double copyBytesPerSecond(vk::Context& context, uint64_t bytes) {
    constexpr uint32_t kCopies = 5; // the fastest counts: a copy slowed by the host's other work says nothing of the device
    const auto& device = context.device();
    constexpr VkBufferUsageFlags usage = VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    vk::GpuBuffer source(device, context.allocator(), bytes, usage, vk::MemoryUse::DeviceLocal, "copy bandwidth source");
    vk::GpuBuffer target(device, context.allocator(), bytes, usage, vk::MemoryUse::DeviceLocal, "copy bandwidth target");
    vk::OneShotCommands commands(device);
    vk::GpuTimer timer(device, "copy bandwidth timer");
    commands.run([&](VkCommandBuffer cmd) {
        vkCmdFillBuffer(cmd, source.get(), 0, VK_WHOLE_SIZE, 0x3f800000u);
        vk::computeChainBarrier(device, cmd);
        const VkBufferCopy region{0, 0, bytes};
        vkCmdCopyBuffer(cmd, source.get(), target.get(), 1, &region);
        vk::computeChainBarrier(device, cmd);
        timer.reset(cmd);
        for (uint32_t i = 0; i < kCopies; ++i) {
            timer.begin(cmd, "copy");
            vkCmdCopyBuffer(cmd, source.get(), target.get(), 1, &region);
            vk::computeChainBarrier(device, cmd);
            timer.end(cmd);
        }
    });
    double fastestMs = 0.0;
    for (const auto& time : timer.read())
        if (fastestMs == 0.0 || time.milliseconds < fastestMs) fastestMs = time.milliseconds;
    return 2.0 * static_cast<double>(bytes) / (fastestMs * 1e-3);
}

} // namespace sw::bench
