#include "commands.hpp"

#include "check.hpp"

#include <stdexcept>

namespace sw::vk {

CommandPool createCommandPool(const Device& device, uint32_t family, VkCommandPoolCreateFlags flags,
                              const std::string& name) {
    VkCommandPoolCreateInfo info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    info.flags = flags;
    info.queueFamilyIndex = family;
    VkCommandPool pool = VK_NULL_HANDLE;
    check(vkCreateCommandPool(device.get(), &info, nullptr, &pool), "vkCreateCommandPool");
    device.setName(pool, name);
    return CommandPool(device.get(), pool);
}

VkCommandBuffer allocateCommandBuffer(const Device& device, VkCommandPool pool, const std::string& name) {
    VkCommandBufferAllocateInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    info.commandPool = pool;
    info.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    info.commandBufferCount = 1;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    check(vkAllocateCommandBuffers(device.get(), &info, &cmd), "vkAllocateCommandBuffers");
    device.setName(cmd, name);
    return cmd;
}

Fence createFence(const Device& device, bool signalled, const std::string& name) {
    VkFenceCreateInfo info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    if (signalled) info.flags = VK_FENCE_CREATE_SIGNALED_BIT;
    VkFence fence = VK_NULL_HANDLE;
    check(vkCreateFence(device.get(), &info, nullptr, &fence), "vkCreateFence");
    device.setName(fence, name);
    return Fence(device.get(), fence);
}

Semaphore createSemaphore(const Device& device, const std::string& name) {
    VkSemaphoreCreateInfo info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    VkSemaphore semaphore = VK_NULL_HANDLE;
    check(vkCreateSemaphore(device.get(), &info, nullptr, &semaphore), "vkCreateSemaphore");
    device.setName(semaphore, name);
    return Semaphore(device.get(), semaphore);
}

OneShotCommands::OneShotCommands(const Device& device)
    : device_(device),
      pool_(createCommandPool(device, device.graphicsQueue().family, VK_COMMAND_POOL_CREATE_TRANSIENT_BIT,
                              "one-shot pool")),
      cmd_(allocateCommandBuffer(device, pool_.get(), "one-shot commands")),
      fence_(createFence(device, false, "one-shot fence")) {}

void OneShotCommands::run(const std::function<void(VkCommandBuffer)>& record) {
    if (running_) throw std::logic_error("OneShotCommands::run inside another run");
    running_ = true;
    struct Done {
        bool& running;
        ~Done() { running = false; }
    } done{running_};
    check(vkResetCommandPool(device_.get(), pool_.get(), 0), "vkResetCommandPool");
    const VkCommandBuffer cmd = cmd_;
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    check(vkBeginCommandBuffer(cmd, &begin), "vkBeginCommandBuffer");
    record(cmd);
    check(vkEndCommandBuffer(cmd), "vkEndCommandBuffer");

    VkCommandBufferSubmitInfo cmdInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cmdInfo.commandBuffer = cmd;
    VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &cmdInfo;
    VkFence fence = fence_.get();
    check(device_.fn().queueSubmit2(device_.graphicsQueue().queue, 1, &submit, fence), "vkQueueSubmit2");
    check(vkWaitForFences(device_.get(), 1, &fence, VK_TRUE, UINT64_MAX), "vkWaitForFences");
    check(vkResetFences(device_.get(), 1, &fence), "vkResetFences");
}

} // namespace sw::vk
