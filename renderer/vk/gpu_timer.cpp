#include "gpu_timer.hpp"

#include "check.hpp"

#include <algorithm>

namespace sw::vk {

GpuTimer::GpuTimer(const Device& device, const std::string& name)
    : device_(device), name_(name), periodMs_(static_cast<double>(device.properties().limits.timestampPeriod) * 1e-6) {
    addBlock();
}

void GpuTimer::addBlock() {
    const std::string suffix = blocks_.empty() ? "" : " " + std::to_string(blocks_.size());
    Block block;
    VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    info.queryType = VK_QUERY_TYPE_TIMESTAMP;
    info.queryCount = kPassesPerBlock * 2;
    VkQueryPool pool = VK_NULL_HANDLE;
    check(vkCreateQueryPool(device_.get(), &info, nullptr, &pool), "vkCreateQueryPool");
    block.timestamps = QueryPool(device_.get(), pool);
    device_.setName(pool, name_ + suffix);
    if (device_.supportsPipelineStatistics()) {
        VkQueryPoolCreateInfo statistics{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
        statistics.queryType = VK_QUERY_TYPE_PIPELINE_STATISTICS;
        statistics.queryCount = kPassesPerBlock;
        statistics.pipelineStatistics = VK_QUERY_PIPELINE_STATISTIC_FRAGMENT_SHADER_INVOCATIONS_BIT;
        check(vkCreateQueryPool(device_.get(), &statistics, nullptr, &pool), "vkCreateQueryPool");
        block.statistics = QueryPool(device_.get(), pool);
        device_.setName(pool, name_ + suffix + " fragments");
    }
    blocks_.push_back(std::move(block));
}

void GpuTimer::resetBlock(VkCommandBuffer cmd, size_t block) {
    if (block >= blocks_.size()) addBlock();
    vkCmdResetQueryPool(cmd, blocks_[block].timestamps.get(), 0, kPassesPerBlock * 2);
    if (blocks_[block].statistics.get()) vkCmdResetQueryPool(cmd, blocks_[block].statistics.get(), 0, kPassesPerBlock);
    resetBlocks_ = block + 1;
}

void GpuTimer::reset(VkCommandBuffer cmd) {
    // The first block; the others when reserve() or a frame's pass first needs them.
    resetBlock(cmd, 0);
    names_.clear();
    counted_.clear();
    open_ = counting_ = false;
}

void GpuTimer::reserve(VkCommandBuffer cmd, size_t passes) {
    const size_t needed = (names_.size() + passes + kPassesPerBlock - 1) / kPassesPerBlock;
    while (resetBlocks_ < needed) resetBlock(cmd, resetBlocks_);
}

void GpuTimer::begin(VkCommandBuffer cmd, const std::string& pass) {
    beginTime(cmd, pass);
    beginFragments(cmd);
}

void GpuTimer::end(VkCommandBuffer cmd) {
    endFragments(cmd);
    endTime(cmd);
}

void GpuTimer::beginTime(VkCommandBuffer cmd, const std::string& pass) {
    if (open_) end(cmd);
    const auto index = static_cast<uint32_t>(names_.size());
    const uint32_t block = index / kPassesPerBlock, slot = index % kPassesPerBlock;
    if (block >= resetBlocks_) resetBlock(cmd, block);
    device_.fn().cmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, blocks_[block].timestamps.get(), slot * 2);
    names_.push_back(pass);
    counted_.push_back(false);
    open_ = true;
}

void GpuTimer::beginFragments(VkCommandBuffer cmd) {
    if (!open_ || counting_ || counted_.back()) return;
    const auto index = static_cast<uint32_t>(names_.size() - 1);
    const Block& block = blocks_[index / kPassesPerBlock];
    if (!block.statistics.get()) return;
    vkCmdBeginQuery(cmd, block.statistics.get(), index % kPassesPerBlock, 0);
    counting_ = true;
    counted_.back() = true;
}

void GpuTimer::endFragments(VkCommandBuffer cmd) {
    if (!counting_) return;
    const auto index = static_cast<uint32_t>(names_.size() - 1);
    vkCmdEndQuery(cmd, blocks_[index / kPassesPerBlock].statistics.get(), index % kPassesPerBlock);
    counting_ = false;
}

void GpuTimer::endTime(VkCommandBuffer cmd) {
    if (!open_) return;
    endFragments(cmd);
    const auto index = static_cast<uint32_t>(names_.size() - 1);
    device_.fn().cmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT, blocks_[index / kPassesPerBlock].timestamps.get(),
                                    (index % kPassesPerBlock) * 2 + 1);
    open_ = false;
}

std::vector<PassTime> GpuTimer::read() {
    std::vector<PassTime> times;
    for (size_t first = 0; first < names_.size(); first += kPassesPerBlock) {
        const Block& block = blocks_[first / kPassesPerBlock];
        const auto count = static_cast<uint32_t>(std::min<size_t>(kPassesPerBlock, names_.size() - first));
        std::vector<uint64_t> ticks(size_t{count} * 2);
        const VkResult result = vkGetQueryPoolResults(device_.get(), block.timestamps.get(), 0, count * 2,
                                                      ticks.size() * sizeof(uint64_t), ticks.data(), sizeof(uint64_t),
                                                      VK_QUERY_RESULT_64_BIT);
        if (result == VK_NOT_READY) return {}; // the frame has not run: nothing to report yet
        check(result, "vkGetQueryPoolResults");
        for (uint32_t i = 0; i < count; ++i) {
            int64_t fragments = -1;
            // Only a query that was begun: waiting on one that never ran would never end.
            if (counted_[first + i]) {
                uint64_t value = 0;
                check(vkGetQueryPoolResults(device_.get(), block.statistics.get(), i, 1, sizeof value, &value, sizeof value,
                                            VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT),
                      "vkGetQueryPoolResults (pipeline statistics)");
                fragments = static_cast<int64_t>(value);
            }
            times.push_back({names_[first + i], static_cast<double>(ticks[2 * i + 1] - ticks[2 * i]) * periodMs_, fragments});
        }
    }
    return times;
}

} // namespace sw::vk
