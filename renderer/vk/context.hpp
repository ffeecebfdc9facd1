#pragma once
// Everything a renderer needs from Vulkan, created in dependency order and
// destroyed in reverse: instance, device, allocator, pipeline cache, pipeline store, uploader,
// one-shot commands.
#include "device.hpp"
#include "instance.hpp"
#include "memory.hpp"
#include "pipeline_cache.hpp"
#include "pipeline_store.hpp"
#include "commands.hpp"
#include "upload.hpp"

#include <filesystem>
#include <memory>

namespace sw::vk {

struct ContextOptions {
    bool validation = false;
    std::string deviceName;
    std::vector<const char*> instanceExtensions; // surface extensions when windowed
    bool swapchain = false;
    std::filesystem::path cacheDirectory; // pipeline cache lives here; empty: memory only
    VkDeviceSize deviceMemoryLimit = 0;   // each heap looks at most this large (0: as the driver says)
};

class Context {
public:
    explicit Context(const ContextOptions& options);
    ~Context();

    const Instance& instance() const { return *instance_; }
    const Device& device() const { return *device_; }
    Allocator& allocator() { return *allocator_; }
    PipelineCache& pipelineCache() { return *pipelineCache_; }
    // Pipelines and layouts by what defines them, kept until the context goes.
    PipelineStore& pipelines() { return *pipelines_; }
    Uploader& uploader() { return *uploader_; }
    // Work recorded, submitted and waited for at once (a pass's set-up, a readback).
    OneShotCommands& commands() { return *commands_; }
    int validationMessages() const { return instance_->messages().total(); }
    // Where compiled SPIR-V and the pipeline cache live (ContextOptions::cacheDirectory).
    const std::filesystem::path& cacheDirectory() const { return cacheDirectory_; }

private:
    std::unique_ptr<Instance> instance_;
    std::unique_ptr<Device> device_;
    std::unique_ptr<Allocator> allocator_;
    std::unique_ptr<PipelineCache> pipelineCache_;
    std::unique_ptr<PipelineStore> pipelines_;
    std::unique_ptr<Uploader> uploader_;
    std::unique_ptr<OneShotCommands> commands_;
    std::filesystem::path cacheDirectory_;
};

} // namespace sw::vk
