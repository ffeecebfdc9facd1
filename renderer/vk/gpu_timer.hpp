#pragma once
// Timestamp queries around every pass, read back once that frame's fence has signalled;
// where the device has pipeline statistics, also the fragments each pass shaded (its
// overdraw, against the pixels of the target). There is no limit on the passes: queries
// come in blocks, and a frame that needs one more block gets it while it records.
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
    static constexpr uint32_t kPassesPerBlock = 16;

    GpuTimer(const Device& device, const std::string& name);

    void reset(VkCommandBuffer cmd); // at the start of the frame's commands, outside any rendering
    // Outside any rendering: a new block's queries are reset where it is first needed.
    void begin(VkCommandBuffer cmd, const std::string& pass);
    void end(VkCommandBuffer cmd);
    // Call after the frame's fence: the times of the passes recorded in that frame.
    std::vector<PassTime> read();
    size_t blocks() const { return blocks_.size(); }

private:
    struct Block {
        QueryPool timestamps;
        QueryPool statistics; // null without pipelineStatisticsQuery
    };
    void addBlock();
    const Device& device_;
    std::string name_;
    std::vector<Block> blocks_;
    std::vector<std::string> names_;
    bool open_ = false;
    double periodMs_;
};

} // namespace sw::vk
