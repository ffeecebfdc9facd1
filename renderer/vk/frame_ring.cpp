#include "frame_ring.hpp"

#include "check.hpp"

#include <atomic>

namespace sw::vk {
namespace {
std::atomic<uint32_t> ringsConstructed{0};
} // namespace

uint32_t FrameRing::constructed() { return ringsConstructed.load(); }

FrameRing::FrameRing(const Device& device, uint32_t framesInFlight, size_t historyFrames)
    : device_(device), historyFrames_(historyFrames) {
    history_.reserve(historyFrames_); // a block of its own from the start, never moved
    ++ringsConstructed;
    slots_.resize(framesInFlight);
    for (uint32_t i = 0; i < framesInFlight; ++i) {
        const std::string suffix = " " + std::to_string(i);
        FrameSlot& slot = slots_[i];
        slot.pool = createCommandPool(device, device.graphicsQueue().family, VK_COMMAND_POOL_CREATE_TRANSIENT_BIT,
                                      "frame pool" + suffix);
        slot.cmd = allocateCommandBuffer(device, slot.pool.get(), "frame commands" + suffix);
        slot.inFlight = createFence(device, true, "frame fence" + suffix);
        slot.imageAvailable = createSemaphore(device, "image available" + suffix);
        slot.renderFinished = createSemaphore(device, "render finished" + suffix);
        slot.timer = std::make_unique<GpuTimer>(device, "frame timestamps" + suffix);
    }
    current_ = framesInFlight - 1;
}

FrameSlot& FrameRing::begin() {
    current_ = (current_ + 1) % size();
    FrameSlot& slot = slots_[current_];
    VkFence fence = slot.inFlight.get();
    check(vkWaitForFences(device_.get(), 1, &fence, VK_TRUE, UINT64_MAX), "vkWaitForFences");
    readTimes(slot);
    check(vkResetFences(device_.get(), 1, &fence), "vkResetFences");
    check(vkResetCommandPool(device_.get(), slot.pool.get(), 0), "vkResetCommandPool");
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    check(vkBeginCommandBuffer(slot.cmd, &begin), "vkBeginCommandBuffer");
    slot.timer->reset(slot.cmd);
    return slot;
}

void FrameRing::submit(FrameSlot& slot, VkSemaphore wait, VkPipelineStageFlags2 waitStage, VkSemaphore signal) {
    check(vkEndCommandBuffer(slot.cmd), "vkEndCommandBuffer");
    VkCommandBufferSubmitInfo cmdInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cmdInfo.commandBuffer = slot.cmd;
    VkSemaphoreSubmitInfo waitInfo{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    waitInfo.semaphore = wait;
    waitInfo.stageMask = waitStage;
    VkSemaphoreSubmitInfo signalInfo{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    signalInfo.semaphore = signal;
    signalInfo.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &cmdInfo;
    submit.waitSemaphoreInfoCount = wait ? 1 : 0;
    submit.pWaitSemaphoreInfos = &waitInfo;
    submit.signalSemaphoreInfoCount = signal ? 1 : 0;
    submit.pSignalSemaphoreInfos = &signalInfo;
    check(device_.fn().queueSubmit2(device_.graphicsQueue().queue, 1, &submit, slot.inFlight.get()), "vkQueueSubmit2");
    slot.submitted = true;
    slot.timesRead = false;
}

void FrameRing::readTimes(FrameSlot& slot) {
    if (!slot.submitted || slot.timesRead) return;
    lastTimes_ = slot.timer->read();
    if (historyFrames_ > 0) {
        if (history_.size() < historyFrames_) history_.push_back(lastTimes_);
        else history_[historyNext_] = lastTimes_; // copy-assigned: the slot's vector and strings keep their buffers
        historyNext_ = (historyNext_ + 1) % historyFrames_;
    }
    slot.timesRead = true;
}

std::vector<std::vector<PassTime>> FrameRing::history() const {
    if (history_.size() < historyFrames_) return history_;
    std::vector<std::vector<PassTime>> ordered(history_.begin() + static_cast<std::ptrdiff_t>(historyNext_), history_.end());
    ordered.insert(ordered.end(), history_.begin(), history_.begin() + static_cast<std::ptrdiff_t>(historyNext_));
    return ordered;
}

void FrameRing::waitAll() {
    for (auto& slot : slots_) {
        VkFence fence = slot.inFlight.get();
        check(vkWaitForFences(device_.get(), 1, &fence, VK_TRUE, UINT64_MAX), "vkWaitForFences");
    }
    // Oldest first: the slot after the current one was submitted before it.
    for (uint32_t i = 1; i <= size(); ++i) readTimes(slots_[(current_ + i) % size()]);
}

} // namespace sw::vk
