#pragma once
// Timestamp queries around every pass, one pool per frame in flight, read back once
// that frame's fence has signalled; where the device has pipeline statistics, also the
// fragments each pass shaded (its overdraw, against the pixels of the target).
#include "device.hpp"

#include <string>
#include <vector>

namespace sw::vk {

struct PassTime {
    std::string name;
    double milliseconds = 0.0;
    int64_t fragments = -1; // fragment shader invocations; -1 where the device cannot count them
};

class GpuTimer {
public:
    GpuTimer(const Device& device, uint32_t maxPasses, const std::string& name);

    void reset(VkCommandBuffer cmd); // at the start of the frame's commands
    void begin(VkCommandBuffer cmd, const std::string& pass);
    void end(VkCommandBuffer cmd);
    // Call after the frame's fence: the times of the passes recorded in that frame.
    std::vector<PassTime> read();

private:
    const Device& device_;
    QueryPool pool_;
    QueryPool statistics_; // null without pipelineStatisticsQuery
    uint32_t maxPasses_;
    std::vector<std::string> names_;
    bool open_ = false;
    double periodMs_;
};

} // namespace sw::vk
