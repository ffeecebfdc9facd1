#pragma once
// The images and buffers a frame graph creates by description. Each keeps its name's
// resource from frame to frame; one whose description changed (the output was resized)
// is made anew, and the old one destroyed once no frame in flight can still use it.
#include "context.hpp"
#include "resources.hpp"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace sw::graph {

class TransientPool {
public:
    TransientPool(vk::Context& context, uint32_t framesInFlight);

    // At the start of a frame's recording, after its slot's fence: what was retired that
    // many frames ago is no longer in use.
    void beginFrame();
    // `usage` only grows: an image once sampled stays sampleable, so frames that differ do
    // not re-create it.
    // `raw`: with a UNORM view too (ImageInfo::rawView).
    vk::GpuImage& image(const std::string& name, VkFormat format, VkExtent2D extent, VkImageUsageFlags usage, bool raw = false);
    vk::GpuBuffer& buffer(const std::string& name, VkDeviceSize size, VkBufferUsageFlags usage);
    size_t imagesCreated() const { return imagesCreated_; }

private:
    template <typename T> void retire(T&& resource);
    vk::Context& context_;
    uint32_t framesInFlight_;
    uint64_t frame_ = 0;
    std::map<std::string, vk::GpuImage> images_;
    std::map<std::string, vk::GpuBuffer> buffers_;
    std::map<std::string, VkBufferUsageFlags> bufferUsage_;
    struct Retired {
        uint64_t frame;
        std::shared_ptr<void> resource;
    };
    std::vector<Retired> retired_;
    size_t imagesCreated_ = 0;
};

} // namespace sw::graph
