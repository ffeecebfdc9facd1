#include "swapchain.hpp"

#include "check.hpp"
#include "commands.hpp"

#include <algorithm>
#include <atomic>

namespace sw::vk {
namespace {
std::atomic<uint32_t> swapchainsConstructed{0};
} // namespace

uint32_t Swapchain::constructed() { return swapchainsConstructed.load(); }

Swapchain::Swapchain(const Device& device, VkSurfaceKHR surface, VkExtent2D wanted, bool vsync)
    : device_(device), surface_(surface), vsync_(vsync) {
    VkBool32 supported = VK_FALSE;
    check(vkGetPhysicalDeviceSurfaceSupportKHR(device.physical(), device.graphicsQueue().family, surface, &supported),
          "vkGetPhysicalDeviceSurfaceSupportKHR");
    if (!supported) throw std::runtime_error("the graphics queue cannot present to this window");
    create(wanted, VK_NULL_HANDLE);
    ++swapchainsConstructed;
}

Swapchain::~Swapchain() {
    if (swapchain_) vkDestroySwapchainKHR(device_.get(), swapchain_, nullptr);
}

void Swapchain::recreate(VkExtent2D wanted, bool vsync) {
    vsync_ = vsync;
    recreate(wanted);
}

void Swapchain::recreate(VkExtent2D wanted) {
    VkSwapchainKHR old = swapchain_;
    create(wanted, old);
    vkDestroySwapchainKHR(device_.get(), old, nullptr);
}

void Swapchain::create(VkExtent2D wanted, VkSwapchainKHR old) {
    VkSurfaceCapabilitiesKHR caps;
    check(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(device_.physical(), surface_, &caps),
          "vkGetPhysicalDeviceSurfaceCapabilitiesKHR");
    uint32_t count = 0;
    check(vkGetPhysicalDeviceSurfaceFormatsKHR(device_.physical(), surface_, &count, nullptr),
          "vkGetPhysicalDeviceSurfaceFormatsKHR");
    std::vector<VkSurfaceFormatKHR> formats(count);
    check(vkGetPhysicalDeviceSurfaceFormatsKHR(device_.physical(), surface_, &count, formats.data()),
          "vkGetPhysicalDeviceSurfaceFormatsKHR");
    VkSurfaceFormatKHR chosen = formats.at(0);
    for (const auto& f : formats)
        if ((f.format == VK_FORMAT_B8G8R8A8_SRGB || f.format == VK_FORMAT_R8G8B8A8_SRGB) &&
            f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR)
            chosen = f;
    uint32_t modeCount = 0;
    check(vkGetPhysicalDeviceSurfacePresentModesKHR(device_.physical(), surface_, &modeCount, nullptr),
          "vkGetPhysicalDeviceSurfacePresentModesKHR");
    std::vector<VkPresentModeKHR> modes(modeCount);
    check(vkGetPhysicalDeviceSurfacePresentModesKHR(device_.physical(), surface_, &modeCount, modes.data()),
          "vkGetPhysicalDeviceSurfacePresentModesKHR");
    VkPresentModeKHR mode = VK_PRESENT_MODE_FIFO_KHR; // always supported: vsync on
    if (!vsync_) {
        for (VkPresentModeKHR candidate : {VK_PRESENT_MODE_MAILBOX_KHR, VK_PRESENT_MODE_IMMEDIATE_KHR})
            if (std::find(modes.begin(), modes.end(), candidate) != modes.end()) {
                mode = candidate;
                break;
            }
    }

    extent_ = caps.currentExtent.width != UINT32_MAX
                  ? caps.currentExtent
                  : VkExtent2D{std::clamp(wanted.width, caps.minImageExtent.width, caps.maxImageExtent.width),
                               std::clamp(wanted.height, caps.minImageExtent.height, caps.maxImageExtent.height)};
    uint32_t imageCount = caps.minImageCount + 1;
    if (caps.maxImageCount) imageCount = std::min(imageCount, caps.maxImageCount);

    VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
    info.surface = surface_;
    info.minImageCount = imageCount;
    info.imageFormat = chosen.format;
    info.imageColorSpace = chosen.colorSpace;
    info.imageExtent = extent_;
    info.imageArrayLayers = 1;
    info.imageUsage = VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
    // Reading back what the window shows (a screenshot) needs the image as a copy source.
    canCapture_ = (caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT) != 0;
    if (canCapture_) info.imageUsage |= VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.preTransform = caps.currentTransform;
    info.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
    info.presentMode = mode;
    info.clipped = VK_TRUE;
    info.oldSwapchain = old;
    check(vkCreateSwapchainKHR(device_.get(), &info, nullptr, &swapchain_), "vkCreateSwapchainKHR");
    format_ = chosen.format;

    check(vkGetSwapchainImagesKHR(device_.get(), swapchain_, &count, nullptr), "vkGetSwapchainImagesKHR");
    images_.resize(count);
    check(vkGetSwapchainImagesKHR(device_.get(), swapchain_, &count, images_.data()), "vkGetSwapchainImagesKHR");
    renderFinished_.clear();
    for (uint32_t i = 0; i < count; ++i) renderFinished_.push_back(createSemaphore(device_, "render finished " + std::to_string(i)));
}

PresentStatus Swapchain::acquire(VkSemaphore signalled, uint32_t& imageIndex) {
    const VkResult result = vkAcquireNextImageKHR(device_.get(), swapchain_, UINT64_MAX, signalled, VK_NULL_HANDLE, &imageIndex);
    if (result == VK_ERROR_OUT_OF_DATE_KHR) return PresentStatus::NeedsRecreate;
    if (result == VK_SUBOPTIMAL_KHR) return PresentStatus::Ok; // the image is acquired: present it, then recreate
    check(result, "vkAcquireNextImageKHR");
    return PresentStatus::Ok;
}

PresentStatus Swapchain::present(VkSemaphore wait, uint32_t imageIndex) {
    VkPresentInfoKHR info{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
    info.waitSemaphoreCount = 1;
    info.pWaitSemaphores = &wait;
    info.swapchainCount = 1;
    info.pSwapchains = &swapchain_;
    info.pImageIndices = &imageIndex;
    const VkResult result = vkQueuePresentKHR(device_.graphicsQueue().queue, &info);
    if (result == VK_ERROR_OUT_OF_DATE_KHR || result == VK_SUBOPTIMAL_KHR) return PresentStatus::NeedsRecreate;
    check(result, "vkQueuePresentKHR");
    return PresentStatus::Ok;
}

} // namespace sw::vk
