#include "headless.hpp"

#include "barrier.hpp"

#include <algorithm>
#include <chrono>
#include <cstring>

namespace sw::render {

HeadlessResult renderHeadless(vk::Context& context, SceneRenderer& renderer, uint32_t frames) {
    const auto& device = context.device();
    const VkExtent2D extent = renderer.colorTarget().extent();
    vk::GpuBuffer readback(device, context.allocator(), VkDeviceSize{extent.width} * extent.height * 4,
                           VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::HostReadback, "readback");
    vk::FrameRing ring(device, 2, 8);
    std::vector<double> frameMs;
    frames = std::max(frames, 1u);
    for (uint32_t frame = 0; frame < frames; ++frame) {
        const auto start = std::chrono::steady_clock::now();
        vk::FrameSlot& slot = ring.begin();
        renderer.record(slot, ring.index());
        if (frame + 1 == frames) {
            VkBufferImageCopy region{};
            region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
            region.imageExtent = {extent.width, extent.height, 1};
            vkCmdCopyImageToBuffer(slot.cmd, renderer.colorTarget().get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                   readback.get(), 1, &region);
            vk::memoryBarrier(device, slot.cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                              VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
        }
        ring.submit(slot);
        if (frame + 1 == frames) ring.waitAll();
        frameMs.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    HeadlessResult result;
    readback.invalidate(device);
    result.image.width = extent.width;
    result.image.height = extent.height;
    result.image.pixels.resize(readback.size());
    std::memcpy(result.image.pixels.data(), readback.mapped(), readback.size());
    result.passTimes = ring.lastTimes();
    result.frameTimes = ring.history();
    std::nth_element(frameMs.begin(), frameMs.begin() + static_cast<long>(frameMs.size() / 2), frameMs.end());
    result.cpuMsPerFrame = frameMs[frameMs.size() / 2];
    result.statistics = renderer.statistics();
    return result;
}

} // namespace sw::render
