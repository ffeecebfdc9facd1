#pragma once
// Buffers and images that own their memory through the block allocator.
#include "memory.hpp"
#include "resource_history.hpp"

#include <string>

namespace sw::vk {

enum class MemoryUse { DeviceLocal, HostUpload, HostReadback };

class GpuBuffer {
public:
    GpuBuffer() = default;
    GpuBuffer(const Device& device, Allocator& allocator, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use,
              const std::string& name);
    GpuBuffer(GpuBuffer&& other) noexcept;
    GpuBuffer& operator=(GpuBuffer&& other) noexcept;
    GpuBuffer(const GpuBuffer&) = delete;
    GpuBuffer& operator=(const GpuBuffer&) = delete;
    ~GpuBuffer();

    VkBuffer get() const { return buffer_.get(); }
    VkDeviceSize size() const { return size_; }
    void* mapped() const { return allocation_.mapped; }
    // Host-visible memory may be non-coherent on real GPUs.
    void flush(const Device& device) const;
    void invalidate(const Device& device) const;
    // Its synchronisation state as the frame graph last left it (resource_history.hpp).
    ResourceHistory& history() { return history_; }

private:
    Buffer buffer_;
    Allocation allocation_;
    Allocator* allocator_ = nullptr;
    VkDeviceSize size_ = 0;
    ResourceHistory history_;
};

struct ImageDesc {
    VkFormat format = VK_FORMAT_R8G8B8A8_UNORM;
    uint32_t width = 1, height = 1;
    uint32_t mipLevels = 1;
    VkImageUsageFlags usage = VK_IMAGE_USAGE_SAMPLED_BIT;
    VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
    bool cube = false; // six square layers viewed as a cube map
    uint32_t depth = 1; // > 1: a 3D (volume) image
    // When set, a second view in this format (the image is made MUTABLE_FORMAT): an sRGB
    // image's bytes read without the decode (rawFormatOf).
    VkFormat rawViewFormat = VK_FORMAT_UNDEFINED;
};

// The UNORM format with an sRGB format's bytes (the format itself for any other: its bytes
// need no other view).
VkFormat rawFormatOf(VkFormat format);

class GpuImage {
public:
    GpuImage() = default;
    GpuImage(const Device& device, Allocator& allocator, const ImageDesc& desc, const std::string& name);
    GpuImage(GpuImage&& other) noexcept;
    GpuImage& operator=(GpuImage&& other) noexcept;
    GpuImage(const GpuImage&) = delete;
    GpuImage& operator=(const GpuImage&) = delete;
    ~GpuImage();

    VkImage get() const { return image_.get(); }
    VkImageView view() const { return view_.get(); }
    VkImageView rawView() const { return rawView_.get(); } // null unless ImageDesc::rawViewFormat
    const ImageDesc& desc() const { return desc_; }
    VkExtent2D extent() const { return {desc_.width, desc_.height}; }
    // Its layout and last use as the frame graph (or whoever set it up) last left it.
    ResourceHistory& history() { return history_; }

private:
    void release();
    Image image_;
    ImageView view_;
    ImageView rawView_;
    Allocation allocation_;
    Allocator* allocator_ = nullptr;
    ImageDesc desc_;
    ResourceHistory history_;
};

} // namespace sw::vk
