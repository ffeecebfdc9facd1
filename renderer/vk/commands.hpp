#pragma once
// One-shot command submission for uploads and readbacks: record, submit, wait.
#include "device.hpp"

#include <functional>

namespace sw::vk {

class OneShotCommands {
public:
    explicit OneShotCommands(const Device& device);
    // Records `record` into the one command buffer, submits it to the graphics queue and
    // waits. The buffer is reset, never freed: the validation layer keeps about 3 KiB for
    // each command buffer ever allocated, freed or not (OneShotCommands.ManyRunsKeepNothingInTheLayer).
    // Not from inside another run: that would reset the buffer being recorded.
    void run(const std::function<void(VkCommandBuffer)>& record);

private:
    const Device& device_;
    CommandPool pool_;
    VkCommandBuffer cmd_ = VK_NULL_HANDLE; // freed with the pool
    Fence fence_;
    bool running_ = false;
};

VkCommandBuffer allocateCommandBuffer(const Device& device, VkCommandPool pool, const std::string& name);
CommandPool createCommandPool(const Device& device, uint32_t family, VkCommandPoolCreateFlags flags,
                              const std::string& name);
Fence createFence(const Device& device, bool signalled, const std::string& name);
Semaphore createSemaphore(const Device& device, const std::string& name);

} // namespace sw::vk
