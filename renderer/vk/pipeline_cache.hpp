#pragma once
// A VkPipelineCache persisted to disk, reused only when the vendor, device, driver
// version and pipelineCacheUUID all match the device in use.
#include "device.hpp"

#include <filesystem>

namespace sw::vk {

class PipelineCache {
public:
    // An empty path keeps the cache in memory only.
    PipelineCache(const Device& device, std::filesystem::path file);
    ~PipelineCache(); // saves
    PipelineCache(const PipelineCache&) = delete;
    PipelineCache& operator=(const PipelineCache&) = delete;

    VkPipelineCache get() const { return cache_.get(); }
    bool loadedFromDisk() const { return loaded_; }
    void save() const;

private:
    const Device& device_;
    std::filesystem::path file_;
    PipelineCacheHandle cache_;
    bool loaded_ = false;
};

} // namespace sw::vk
