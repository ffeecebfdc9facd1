#include "gpu_timer.hpp"

#include "check.hpp"

namespace sw::vk {

GpuTimer::GpuTimer(const Device& device, uint32_t maxPasses, const std::string& name)
    : device_(device), maxPasses_(maxPasses), periodMs_(static_cast<double>(device.properties().limits.timestampPeriod) * 1e-6) {
    VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    info.queryType = VK_QUERY_TYPE_TIMESTAMP;
    info.queryCount = maxPasses * 2;
    VkQueryPool pool = VK_NULL_HANDLE;
    check(vkCreateQueryPool(device.get(), &info, nullptr, &pool), "vkCreateQueryPool");
    pool_ = QueryPool(device.get(), pool);
    device.setName(pool, name);
    if (!device.supportsPipelineStatistics()) return;
    VkQueryPoolCreateInfo statistics{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    statistics.queryType = VK_QUERY_TYPE_PIPELINE_STATISTICS;
    statistics.queryCount = maxPasses;
    statistics.pipelineStatistics = VK_QUERY_PIPELINE_STATISTIC_FRAGMENT_SHADER_INVOCATIONS_BIT;
    check(vkCreateQueryPool(device.get(), &statistics, nullptr, &pool), "vkCreateQueryPool");
    statistics_ = QueryPool(device.get(), pool);
    device.setName(pool, name + " fragments");
}

void GpuTimer::reset(VkCommandBuffer cmd) {
    vkCmdResetQueryPool(cmd, pool_.get(), 0, maxPasses_ * 2);
    if (statistics_.get()) vkCmdResetQueryPool(cmd, statistics_.get(), 0, maxPasses_);
    names_.clear();
}

void GpuTimer::begin(VkCommandBuffer cmd, const std::string& pass) {
    if (names_.size() >= maxPasses_ || open_) return;
    device_.fn().cmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, pool_.get(), static_cast<uint32_t>(names_.size() * 2));
    if (statistics_.get()) vkCmdBeginQuery(cmd, statistics_.get(), static_cast<uint32_t>(names_.size()), 0);
    names_.push_back(pass);
    open_ = true;
}

void GpuTimer::end(VkCommandBuffer cmd) {
    if (!open_) return;
    if (statistics_.get()) vkCmdEndQuery(cmd, statistics_.get(), static_cast<uint32_t>(names_.size() - 1));
    device_.fn().cmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT, pool_.get(),
                         static_cast<uint32_t>(names_.size() * 2 - 1));
    open_ = false;
}

std::vector<PassTime> GpuTimer::read() {
    std::vector<PassTime> times;
    if (names_.empty()) return times;
    std::vector<uint64_t> ticks(names_.size() * 2);
    const VkResult result =
        vkGetQueryPoolResults(device_.get(), pool_.get(), 0, static_cast<uint32_t>(ticks.size()),
                              ticks.size() * sizeof(uint64_t), ticks.data(), sizeof(uint64_t), VK_QUERY_RESULT_64_BIT);
    if (result == VK_NOT_READY) return times; // the frame has not run: nothing to report yet
    check(result, "vkGetQueryPoolResults");
    for (size_t i = 0; i < names_.size(); ++i)
        times.push_back({names_[i], static_cast<double>(ticks[2 * i + 1] - ticks[2 * i]) * periodMs_});
    if (!statistics_.get()) return times;
    std::vector<uint64_t> fragments(names_.size());
    check(vkGetQueryPoolResults(device_.get(), statistics_.get(), 0, static_cast<uint32_t>(fragments.size()),
                                fragments.size() * sizeof(uint64_t), fragments.data(), sizeof(uint64_t),
                                VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT),
          "vkGetQueryPoolResults (pipeline statistics)");
    for (size_t i = 0; i < names_.size(); ++i) times[i].fragments = static_cast<int64_t>(fragments[i]);
    return times;
}

} // namespace sw::vk
