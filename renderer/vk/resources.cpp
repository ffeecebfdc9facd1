#include "resources.hpp"

#include "check.hpp"

#include <utility>

namespace sw::vk {
namespace {

VkMemoryPropertyFlags requiredFlags(MemoryUse use) {
    switch (use) {
    case MemoryUse::DeviceLocal: return 0;
    case MemoryUse::HostUpload:
    case MemoryUse::HostReadback: return VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT;
    }
    return 0;
}

VkMemoryPropertyFlags preferredFlags(MemoryUse use) {
    switch (use) {
    case MemoryUse::DeviceLocal: return VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
    case MemoryUse::HostUpload: return VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    case MemoryUse::HostReadback: return VK_MEMORY_PROPERTY_HOST_CACHED_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    }
    return 0;
}

} // namespace

GpuBuffer::GpuBuffer(const Device& device, Allocator& allocator, VkDeviceSize size, VkBufferUsageFlags usage,
                     MemoryUse use, const std::string& name)
    : allocator_(&allocator), size_(size) {
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    VkBuffer handle = VK_NULL_HANDLE;
    check(vkCreateBuffer(device.get(), &info, nullptr, &handle), "vkCreateBuffer");
    buffer_ = Buffer(device.get(), handle);
    device.setName(handle, name);
    VkMemoryRequirements requirements;
    vkGetBufferMemoryRequirements(device.get(), handle, &requirements);
    allocation_ = allocator.allocate(requirements, requiredFlags(use), preferredFlags(use), name);
    check(vkBindBufferMemory(device.get(), handle, allocation_.memory, allocation_.offset), "vkBindBufferMemory");
}

GpuBuffer::GpuBuffer(GpuBuffer&& other) noexcept
    : buffer_(std::move(other.buffer_)), allocation_(std::exchange(other.allocation_, {})),
      allocator_(std::exchange(other.allocator_, nullptr)), size_(std::exchange(other.size_, 0)),
      history_(std::exchange(other.history_, {})) {}

GpuBuffer& GpuBuffer::operator=(GpuBuffer&& other) noexcept {
    if (this != &other) {
        buffer_.reset();
        if (allocator_) allocator_->free(allocation_);
        buffer_ = std::move(other.buffer_);
        allocation_ = std::exchange(other.allocation_, {});
        allocator_ = std::exchange(other.allocator_, nullptr);
        size_ = std::exchange(other.size_, 0);
        history_ = std::exchange(other.history_, {});
    }
    return *this;
}

GpuBuffer::~GpuBuffer() {
    buffer_.reset();
    if (allocator_) allocator_->free(allocation_);
    allocator_ = nullptr;
}

void GpuBuffer::flush(const Device& device) const {
    VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
    range.memory = allocation_.memory;
    const VkDeviceSize atom = device.properties().limits.nonCoherentAtomSize;
    range.offset = allocation_.offset / atom * atom;
    range.size = VK_WHOLE_SIZE;
    check(vkFlushMappedMemoryRanges(device.get(), 1, &range), "vkFlushMappedMemoryRanges");
}

void GpuBuffer::invalidate(const Device& device) const {
    VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
    range.memory = allocation_.memory;
    const VkDeviceSize atom = device.properties().limits.nonCoherentAtomSize;
    range.offset = allocation_.offset / atom * atom;
    range.size = VK_WHOLE_SIZE;
    check(vkInvalidateMappedMemoryRanges(device.get(), 1, &range), "vkInvalidateMappedMemoryRanges");
}

GpuImage::GpuImage(const Device& device, Allocator& allocator, const ImageDesc& desc, const std::string& name)
    : allocator_(&allocator), desc_(desc) {
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.imageType = desc.depth > 1 ? VK_IMAGE_TYPE_3D : VK_IMAGE_TYPE_2D;
    info.format = desc.format;
    info.extent = {desc.width, desc.height, desc.depth};
    info.mipLevels = desc.mipLevels;
    info.arrayLayers = desc.cube ? 6 : 1;
    if (desc.cube) info.flags = VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT;
    // The two formats it is viewed in, listed: a device may then keep compressing it.
    const VkFormat viewFormats[] = {desc.format, desc.rawViewFormat};
    VkImageFormatListCreateInfo formatList{VK_STRUCTURE_TYPE_IMAGE_FORMAT_LIST_CREATE_INFO};
    formatList.viewFormatCount = 2;
    formatList.pViewFormats = viewFormats;
    if (desc.rawViewFormat != VK_FORMAT_UNDEFINED) {
        info.flags |= VK_IMAGE_CREATE_MUTABLE_FORMAT_BIT;
        info.pNext = &formatList;
    }
    info.samples = VK_SAMPLE_COUNT_1_BIT;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = desc.usage;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkImage handle = VK_NULL_HANDLE;
    check(vkCreateImage(device.get(), &info, nullptr, &handle), "vkCreateImage");
    image_ = Image(device.get(), handle);
    device.setName(handle, name);
    VkMemoryRequirements requirements;
    vkGetImageMemoryRequirements(device.get(), handle, &requirements);
    allocation_ = allocator.allocate(requirements, 0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, name);
    check(vkBindImageMemory(device.get(), handle, allocation_.memory, allocation_.offset), "vkBindImageMemory");

    VkImageViewCreateInfo viewInfo{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    viewInfo.image = handle;
    viewInfo.viewType = desc.cube ? VK_IMAGE_VIEW_TYPE_CUBE : desc.depth > 1 ? VK_IMAGE_VIEW_TYPE_3D : VK_IMAGE_VIEW_TYPE_2D;
    viewInfo.format = desc.format;
    viewInfo.subresourceRange = {desc.aspect, 0, desc.mipLevels, 0, desc.cube ? 6u : 1u};
    VkImageView view = VK_NULL_HANDLE;
    check(vkCreateImageView(device.get(), &viewInfo, nullptr, &view), "vkCreateImageView");
    view_ = ImageView(device.get(), view);
    device.setName(view, name + " view");
    if (desc.rawViewFormat != VK_FORMAT_UNDEFINED) {
        viewInfo.format = desc.rawViewFormat;
        check(vkCreateImageView(device.get(), &viewInfo, nullptr, &view), "vkCreateImageView");
        rawView_ = ImageView(device.get(), view);
        device.setName(view, name + " raw view");
    }
}

VkFormat rawFormatOf(VkFormat format) {
    switch (format) {
    case VK_FORMAT_R8G8B8A8_SRGB: return VK_FORMAT_R8G8B8A8_UNORM;
    case VK_FORMAT_B8G8R8A8_SRGB: return VK_FORMAT_B8G8R8A8_UNORM;
    default: return format;
    }
}

GpuImage::GpuImage(GpuImage&& other) noexcept
    : image_(std::move(other.image_)), view_(std::move(other.view_)), rawView_(std::move(other.rawView_)), allocation_(std::exchange(other.allocation_, {})),
      allocator_(std::exchange(other.allocator_, nullptr)), desc_(other.desc_), history_(std::exchange(other.history_, {})) {}

GpuImage& GpuImage::operator=(GpuImage&& other) noexcept {
    if (this != &other) {
        release();
        image_ = std::move(other.image_);
        view_ = std::move(other.view_);
        rawView_ = std::move(other.rawView_);
        allocation_ = std::exchange(other.allocation_, {});
        allocator_ = std::exchange(other.allocator_, nullptr);
        desc_ = other.desc_;
        history_ = std::exchange(other.history_, {});
    }
    return *this;
}

GpuImage::~GpuImage() { release(); }

void GpuImage::release() {
    rawView_.reset();
    view_.reset();
    image_.reset();
    if (allocator_) allocator_->free(allocation_);
    allocator_ = nullptr;
}

} // namespace sw::vk
