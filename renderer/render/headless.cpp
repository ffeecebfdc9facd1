#include "headless.hpp"

#include "barrier.hpp"

#include <algorithm>
#include <chrono>
#include <cstring>

namespace sw::render {

HeadlessPresenter::HeadlessPresenter(vk::Context& context, VkExtent2D extent)
    : context_(context), extent_(extent),
      readback_(context.device(), context.allocator(), VkDeviceSize{extent.width} * extent.height * 4,
                VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::HostReadback, "readback"),
      ring_(context.device(), 2) {}

HeadlessPresenter::~HeadlessPresenter() {
    try {
        ring_.waitAll();
    } catch (...) {
        // Destruction must not throw; the device wait in the context's destructor follows.
    }
}

std::optional<Rgba8Image> HeadlessPresenter::frame(SceneRenderer& renderer, bool capture) {
    const auto& device = context_.device();
    vk::FrameSlot& slot = ring_.begin();
    renderer.record(slot, ring_.index());
    if (capture) {
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {extent_.width, extent_.height, 1};
        vkCmdCopyImageToBuffer(slot.cmd, renderer.colorTarget().get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                               readback_.get(), 1, &region);
        vk::memoryBarrier(device, slot.cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                          VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
    }
    ring_.submit(slot);
    if (!capture) return std::nullopt;
    ring_.waitAll();
    readback_.invalidate(device);
    Rgba8Image image{extent_.width, extent_.height, std::vector<uint8_t>(readback_.size())};
    std::memcpy(image.pixels.data(), readback_.mapped(), readback_.size());
    return image;
}

HeadlessResult renderHeadless(vk::Context& context, SceneRenderer& renderer, uint32_t frames) {
    HeadlessPresenter presenter(context, renderer.colorTarget().extent());
    std::vector<double> frameMs;
    HeadlessResult result;
    frames = std::max(frames, 1u);
    for (uint32_t frame = 0; frame < frames; ++frame) {
        const auto start = std::chrono::steady_clock::now();
        if (auto image = presenter.frame(renderer, frame + 1 == frames)) result.image = std::move(*image);
        frameMs.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    result.passTimes = presenter.ring().lastTimes();
    result.frameTimes = presenter.ring().history();
    std::nth_element(frameMs.begin(), frameMs.begin() + static_cast<long>(frameMs.size() / 2), frameMs.end());
    result.cpuMsPerFrame = frameMs[frameMs.size() / 2];
    result.statistics = renderer.statistics();
    return result;
}

} // namespace sw::render
