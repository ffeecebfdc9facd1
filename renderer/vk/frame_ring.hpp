#pragma once
// Frames in flight: each slot has its own command buffer, fence, semaphores and GPU
// timer, so the CPU records frame N+1 while the GPU still runs frame N.
#include "commands.hpp"
#include "gpu_timer.hpp"

#include <memory>
#include <vector>

namespace sw::vk {

struct FrameSlot {
    CommandPool pool;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    Fence inFlight;
    Semaphore imageAvailable; // used by the windowed path
    Semaphore renderFinished;
    std::unique_ptr<GpuTimer> timer;
    bool submitted = false;
    bool timesRead = true; // this slot's last submission has had its timings read
};

class FrameRing {
public:
    // `historyFrames`: how many completed frames' timings history() keeps (0: none, only
    // the last frame's). Only a caller that reads them asks: a window's ring keeps none.
    FrameRing(const Device& device, uint32_t framesInFlight, size_t historyFrames = 0);

    // Waits for the slot's previous use, reads its timings, resets it, begins recording.
    FrameSlot& begin();
    // Ends recording and submits; waits on `wait` (at `waitStage`) and signals `signal` when given.
    void submit(FrameSlot& slot, VkSemaphore wait = VK_NULL_HANDLE,
                VkPipelineStageFlags2 waitStage = VK_PIPELINE_STAGE_2_NONE, VkSemaphore signal = VK_NULL_HANDLE);
    void waitAll();
    // Frame rings constructed in this process: tests check a tier switch keeps the window's.
    static uint32_t constructed();

    uint32_t index() const { return current_; }
    uint32_t size() const { return static_cast<uint32_t>(slots_.size()); }
    // Timings of the most recently completed frame.
    const std::vector<PassTime>& lastTimes() const { return lastTimes_; }
    // The completed frames' timings, oldest first (each frame once): the last
    // historyFrames of them, so that hours of play do not hold every frame's.
    static constexpr size_t kHistoryFrames = 4096; // what a caller that reads the history asks for
    std::vector<std::vector<PassTime>> history() const;

private:
    const Device& device_;
    std::vector<FrameSlot> slots_;
    uint32_t current_ = 0;
    std::vector<PassTime> lastTimes_;
    // A ring of historyFrames_ frames written in place: once it is full a frame's timings
    // reuse the buffers of the frame they replace. Its thousands of small blocks still
    // move as the passes change (a longer name, a frame with more passes), so a ring
    // nobody reads is not kept (docs/reliability.md).
    size_t historyFrames_ = 0;
    std::vector<std::vector<PassTime>> history_;
    size_t historyNext_ = 0;
    void readTimes(FrameSlot& slot);
};

} // namespace sw::vk
