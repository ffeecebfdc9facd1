#include "windowed.hpp"

#include "barrier.hpp"
#include "swapchain.hpp"

#include <chrono>

namespace sw::render {
namespace {

void blitToSwapchain(const vk::Device& device, VkCommandBuffer cmd, const vk::GpuImage& source, VkImage target,
                     VkExtent2D targetExtent) {
    vk::imageBarrier(device, cmd, target, VK_IMAGE_ASPECT_COLOR_BIT,
                     {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_NONE},
                     {VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT});
    VkImageBlit region{};
    region.srcSubresource = region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.srcOffsets[1] = {static_cast<int32_t>(source.extent().width), static_cast<int32_t>(source.extent().height), 1};
    region.dstOffsets[1] = {static_cast<int32_t>(targetExtent.width), static_cast<int32_t>(targetExtent.height), 1};
    vkCmdBlitImage(cmd, source.get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1,
                   &region, VK_FILTER_NEAREST);
    vk::imageBarrier(device, cmd, target, VK_IMAGE_ASPECT_COLOR_BIT,
                     {VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT},
                     {VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE});
}

} // namespace

WindowedResult runWindowLoop(const WindowSystem& windows, Window& window, vk::Context& context, SceneRenderer& renderer,
                             const WindowedOptions& options) {
    const auto& device = context.device();
    vk::Swapchain swapchain(device, window.surface(), window.framebufferSize(), options.vsync);
    renderer.resize(swapchain.extent().width, swapchain.extent().height);
    vk::FrameRing ring(device, 2, 8);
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
        if (options.beforeFrame && !options.beforeFrame(seconds)) break;

        vk::FrameSlot& slot = ring.begin();
        uint32_t imageIndex = 0;
        if (swapchain.acquire(slot.imageAvailable.get(), imageIndex) == vk::PresentStatus::NeedsRecreate) {
            // Nothing was acquired: submit the empty frame so the slot's fence signals again.
            ring.submit(slot);
            recreate = true;
            continue;
        }
        renderer.record(slot, ring.index());
        blitToSwapchain(device, slot.cmd, renderer.colorTarget(), swapchain.image(imageIndex), swapchain.extent());
        ring.submit(slot, slot.imageAvailable.get(), VK_PIPELINE_STAGE_2_BLIT_BIT, swapchain.renderFinished(imageIndex));
        if (swapchain.present(swapchain.renderFinished(imageIndex), imageIndex) == vk::PresentStatus::NeedsRecreate)
            recreate = true;
        result.framesPresented++;
    }
    ring.waitAll();
    device.waitIdle();
    return result;
}

} // namespace sw::render
