#include "windowed.hpp"

#include "barrier.hpp"
#include "swapchain.hpp"

#include <chrono>
#include <cstring>
#include <stdexcept>

namespace sw::render {
namespace {

// With `thenCopy` the image is left as a copy source for recordCapture, else ready to present.
void blitToSwapchain(const vk::Device& device, VkCommandBuffer cmd, const vk::GpuImage& source, VkImage target,
                     VkExtent2D targetExtent, bool thenCopy) {
    vk::imageBarrier(device, cmd, target, VK_IMAGE_ASPECT_COLOR_BIT,
                     {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_NONE},
                     {VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT});
    VkImageBlit region{};
    region.srcSubresource = region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.srcOffsets[1] = {static_cast<int32_t>(source.extent().width), static_cast<int32_t>(source.extent().height), 1};
    region.dstOffsets[1] = {static_cast<int32_t>(targetExtent.width), static_cast<int32_t>(targetExtent.height), 1};
    vkCmdBlitImage(cmd, source.get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1,
                   &region, VK_FILTER_NEAREST);
    const vk::ImageState next = thenCopy ? vk::ImageState{VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                                                          VK_ACCESS_2_TRANSFER_READ_BIT}
                                         : vk::ImageState{VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_PIPELINE_STAGE_2_NONE,
                                                          VK_ACCESS_2_NONE};
    vk::imageBarrier(device, cmd, target, VK_IMAGE_ASPECT_COLOR_BIT,
                     {VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT}, next);
}

// Copies the presentable image, between the blit and the present, into `readback`.
void recordCapture(const vk::Device& device, VkCommandBuffer cmd, VkImage image, VkExtent2D extent, VkBuffer readback) {
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {extent.width, extent.height, 1};
    vkCmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback, 1, &region);
    vk::imageBarrier(device, cmd, image, VK_IMAGE_ASPECT_COLOR_BIT,
                     {VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT},
                     {VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE});
    vk::memoryBarrier(device, cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                      VK_ACCESS_2_HOST_READ_BIT);
}

Rgba8Image readCapture(const vk::Device& device, const vk::GpuBuffer& readback, VkExtent2D extent, VkFormat format) {
    readback.invalidate(device);
    Rgba8Image image{extent.width, extent.height, std::vector<uint8_t>(size_t{extent.width} * extent.height * 4)};
    std::memcpy(image.pixels.data(), readback.mapped(), image.pixels.size());
    const bool bgra = format == VK_FORMAT_B8G8R8A8_SRGB || format == VK_FORMAT_B8G8R8A8_UNORM;
    for (size_t i = 0; i < image.pixels.size(); i += 4) {
        if (bgra) std::swap(image.pixels[i], image.pixels[i + 2]);
        image.pixels[i + 3] = 255; // the window is opaque whatever the image's alpha holds
    }
    return image;
}

} // namespace

WindowedResult runWindowLoop(const WindowSystem& windows, Window& window, vk::Context& context, SceneRenderer& renderer,
                             const WindowedOptions& options) {
    const auto& device = context.device();
    vk::Swapchain swapchain(device, window.surface(), window.framebufferSize(), options.vsync);
    renderer.resize(swapchain.extent().width, swapchain.extent().height);
    vk::FrameRing ring(device, 2);
    WindowedResult result;
    uint32_t resizesDone = 0;
    bool recreate = false;
    auto last = std::chrono::steady_clock::now();

    while (!window.shouldClose() && (options.frames == 0 || result.framesPresented < options.frames)) {
        windows.poll();
        if (options.resizeCycles > resizesDone && result.framesPresented % 3 == 2) {
            // Alternate sizes, including tiny ones, so every code path of recreation runs.
            const uint32_t step = resizesDone++;
            window.requestSize(64 + (step * 37) % 900, 48 + (step * 53) % 600);
        }
        if (window.takeResized()) recreate = true;
        VkExtent2D size = window.framebufferSize();
        if (size.width == 0 || size.height == 0) { // minimised: nothing to present to
            windows.waitEvents();
            continue;
        }
        if (recreate) {
            ring.waitAll();
            device.waitIdle();
            swapchain.recreate(size);
            renderer.resize(swapchain.extent().width, swapchain.extent().height);
            result.swapchainRecreations++;
            recreate = false;
        }

        const auto now = std::chrono::steady_clock::now();
        const double seconds = std::chrono::duration<double>(now - last).count();
        last = now;
        const FrameRequest request = options.beforeFrame ? options.beforeFrame(seconds) : FrameRequest::Render;
        if (request == FrameRequest::Stop) break;
        const bool capture = request == FrameRequest::RenderAndCapture && options.onCapture;
        if (capture && !swapchain.canCapture())
            throw std::runtime_error("this surface's images cannot be copied from: no window screenshot");
        vk::GpuBuffer readback;
        if (capture)
            readback = vk::GpuBuffer(device, context.allocator(),
                                     VkDeviceSize{swapchain.extent().width} * swapchain.extent().height * 4,
                                     VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::HostReadback, "window capture");

        vk::FrameSlot& slot = ring.begin();
        uint32_t imageIndex = 0;
        if (swapchain.acquire(slot.imageAvailable.get(), imageIndex) == vk::PresentStatus::NeedsRecreate) {
            // Nothing was acquired: submit the empty frame so the slot's fence signals again.
            ring.submit(slot);
            recreate = true;
            continue;
        }
        renderer.record(slot, ring.index());
        blitToSwapchain(device, slot.cmd, renderer.colorTarget(), swapchain.image(imageIndex), swapchain.extent(), capture);
        if (capture) recordCapture(device, slot.cmd, swapchain.image(imageIndex), swapchain.extent(), readback.get());
        ring.submit(slot, slot.imageAvailable.get(), VK_PIPELINE_STAGE_2_BLIT_BIT, swapchain.renderFinished(imageIndex));
        if (swapchain.present(swapchain.renderFinished(imageIndex), imageIndex) == vk::PresentStatus::NeedsRecreate)
            recreate = true;
        result.framesPresented++;
        if (capture) {
            ring.waitAll();
            options.onCapture(readCapture(device, readback, swapchain.extent(), swapchain.format()));
        }
    }
    ring.waitAll();
    device.waitIdle();
    return result;
}

} // namespace sw::render
