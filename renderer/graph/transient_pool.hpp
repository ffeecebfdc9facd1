#pragma once
// The images and buffers a frame graph creates by description. Each keeps its name's
// resource from frame to frame; one whose description changed (the output was resized)
// is made anew, and the old one destroyed once no frame in flight can still use it. One
// that no frame has asked for in kReleaseAfterUnusedFrames (a post effect switched off, a
// tier's pass that the new tier lacks) is released the same way, so a long session that
// tries every configuration holds only what the current one uses.
#include "context.hpp"
#include "resources.hpp"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace sw::graph {

class TransientPool {
public:
    // Long enough that a pass which skips a few frames (nothing alive to draw) keeps its
    // resources; short enough that a switched-off effect's memory returns within seconds.
    static constexpr uint64_t kReleaseAfterUnusedFrames = 120;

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
    size_t imagesHeld() const { return images_.size(); }

private:
    template <typename T> void retire(T&& resource);
    template <typename T> void releaseUnused(std::map<std::string, T>& held, std::map<std::string, uint64_t>& lastUsed);
    vk::Context& context_;
    uint32_t framesInFlight_;
    uint64_t frame_ = 0;
    std::map<std::string, vk::GpuImage> images_;
    std::map<std::string, vk::GpuBuffer> buffers_;
    std::map<std::string, VkBufferUsageFlags> bufferUsage_;
    std::map<std::string, uint64_t> imageUsed_, bufferUsed_; // the frame that last asked for each
    struct Retired {
        uint64_t frame;
        std::shared_ptr<void> resource;
    };
    std::vector<Retired> retired_;
    size_t imagesCreated_ = 0;
};

} // namespace sw::graph
