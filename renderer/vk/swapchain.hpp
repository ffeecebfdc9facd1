#pragma once
// The swapchain for a surface. Acquire and present report SUBOPTIMAL and OUT_OF_DATE
// as normal outcomes; the owner recreates the swapchain then (and on resize).
#include "device.hpp"

#include <vector>

namespace sw::vk {

enum class PresentStatus { Ok, NeedsRecreate };

class Swapchain {
public:
    Swapchain(const Device& device, VkSurfaceKHR surface, VkExtent2D wanted, bool vsync);
    ~Swapchain();
    Swapchain(const Swapchain&) = delete;
    Swapchain& operator=(const Swapchain&) = delete;

    // Rebuilds for a new size, or another present mode; the caller has waited for the
    // device to be idle.
    void recreate(VkExtent2D wanted);
    void recreate(VkExtent2D wanted, bool vsync);
    bool vsync() const { return vsync_; }
    // Swapchains constructed in this process (a recreation is not a new one): tests check
    // that a tier or post-effect switch keeps the window's.
    static uint32_t constructed();

    // On NeedsRecreate, imageIndex is not valid and nothing was acquired.
    PresentStatus acquire(VkSemaphore signalled, uint32_t& imageIndex);
    PresentStatus present(VkSemaphore wait, uint32_t imageIndex);

    VkExtent2D extent() const { return extent_; }
    VkFormat format() const { return format_; }
    bool canCapture() const { return canCapture_; } // images can be copied from (TRANSFER_SRC)
    VkImage image(uint32_t index) const { return images_[index]; }
    uint32_t imageCount() const { return static_cast<uint32_t>(images_.size()); }
    // Semaphore signalled when rendering into image `index` is done: one per image, so
    // a semaphore is never reused before its present has consumed it.
    VkSemaphore renderFinished(uint32_t index) const { return renderFinished_[index].get(); }

private:
    void create(VkExtent2D wanted, VkSwapchainKHR old);

    const Device& device_;
    VkSurfaceKHR surface_;
    bool vsync_;
    VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
    bool canCapture_ = false;
    VkFormat format_ = VK_FORMAT_UNDEFINED;
    VkExtent2D extent_{};
    std::vector<VkImage> images_;
    std::vector<Semaphore> renderFinished_;
};

} // namespace sw::vk
