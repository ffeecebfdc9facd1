#include "context.hpp"

namespace sw::vk {

Context::Context(const ContextOptions& options) : cacheDirectory_(options.cacheDirectory) {
    instance_ = std::make_unique<Instance>(InstanceOptions{options.validation, options.instanceExtensions});
    device_ = std::make_unique<Device>(*instance_, DeviceOptions{options.deviceName, options.swapchain});
    allocator_ = std::make_unique<Allocator>(*device_, VkDeviceSize{64} << 20, options.deviceMemoryLimit);
    pipelineCache_ = std::make_unique<PipelineCache>(
        *device_, options.cacheDirectory.empty() ? std::filesystem::path{} : options.cacheDirectory / "pipelines.bin");
    pipelines_ = std::make_unique<PipelineStore>(*device_);
    uploader_ = std::make_unique<Uploader>(*device_, *allocator_);
    commands_ = std::make_unique<OneShotCommands>(*device_);
}

Context::~Context() {
    if (device_) vkDeviceWaitIdle(device_->get());
}

} // namespace sw::vk
