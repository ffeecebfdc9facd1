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
    // Outside any rendering: resets the queries of `passes` more passes now, so that they
    // can begin inside one.
    void reserve(VkCommandBuffer cmd, size_t passes);
    // A timestamp, then counting fragments. Outside any rendering, unless reserve()
    // covered the pass: a new block's queries are reset where it is first needed.
    void begin(VkCommandBuffer cmd, const std::string& pass);
    void end(VkCommandBuffer cmd);
    // The same in halves, for a pass whose rendering begins or ends between them: a
    // timestamp may sit on either side of a rendering's edge, a statistics query must
    // begin and end on the same side.
    void beginTime(VkCommandBuffer cmd, const std::string& pass);
    void beginFragments(VkCommandBuffer cmd);
    void endFragments(VkCommandBuffer cmd);
    void endTime(VkCommandBuffer cmd);
    // Call after the frame's fence: the times of the passes recorded in that frame.
    std::vector<PassTime> read();
    size_t blocks() const { return blocks_.size(); }

private:
    struct Block {
        QueryPool timestamps;
        QueryPool statistics; // null without pipelineStatisticsQuery
    };
    void addBlock();
    void resetBlock(VkCommandBuffer cmd, size_t block);
    const Device& device_;
    std::string name_;
    std::vector<Block> blocks_;
    std::vector<std::string> names_;
    std::vector<bool> counted_; // per pass: its fragments were counted
    size_t resetBlocks_ = 0; // this frame's blocks whose queries are reset
    bool open_ = false;     // a pass's first timestamp is written, its second not yet
    bool counting_ = false; // its statistics query is active
    double periodMs_;
};

} // namespace sw::vk
