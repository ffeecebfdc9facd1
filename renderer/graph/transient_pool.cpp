#include "transient_pool.hpp"

#include "graph_decl.hpp"

#include <algorithm>
#include <type_traits>

namespace sw::graph {

TransientPool::TransientPool(vk::Context& context, uint32_t framesInFlight)
    : context_(context), framesInFlight_(std::max(framesInFlight, 1u)) {}

void TransientPool::beginFrame() {
    ++frame_;
    std::erase_if(retired_, [&](const Retired& r) { return r.frame + framesInFlight_ <= frame_; });
    releaseUnused(images_, imageUsed_);
    releaseUnused(buffers_, bufferUsed_);
}

template <typename T> void TransientPool::retire(T&& resource) {
    retired_.push_back({frame_, std::make_shared<std::decay_t<T>>(std::forward<T>(resource))});
}

template <typename T>
void TransientPool::releaseUnused(std::map<std::string, T>& held, std::map<std::string, uint64_t>& lastUsed) {
    for (auto it = held.begin(); it != held.end();) {
        if (lastUsed[it->first] + kReleaseAfterUnusedFrames < frame_) {
            retire(std::move(it->second));
            lastUsed.erase(it->first);
            if constexpr (std::is_same_v<T, vk::GpuBuffer>) bufferUsage_.erase(it->first); // asked for again: its new usage
            it = held.erase(it);
        } else {
            ++it;
        }
    }
}

vk::GpuImage& TransientPool::image(const std::string& name, VkFormat format, VkExtent2D extent, VkImageUsageFlags usage,
                                   bool raw) {
    const VkFormat rawFormat = raw && vk::rawFormatOf(format) != format ? vk::rawFormatOf(format) : VK_FORMAT_UNDEFINED;
    imageUsed_[name] = frame_;
    auto it = images_.find(name);
    if (it != images_.end()) {
        const vk::ImageDesc& desc = it->second.desc();
        const bool fits = desc.format == format && desc.width == extent.width && desc.height == extent.height &&
                          (desc.usage & usage) == usage && desc.rawViewFormat == rawFormat;
        if (fits) return it->second;
        usage |= desc.usage;
        retire(std::move(it->second));
        images_.erase(it);
    }
    vk::ImageDesc desc;
    desc.format = format;
    desc.width = extent.width;
    desc.height = extent.height;
    desc.usage = usage;
    desc.aspect = aspectOf(format);
    desc.rawViewFormat = rawFormat;
    ++imagesCreated_;
    return images_.emplace(name, vk::GpuImage(context_.device(), context_.allocator(), desc, name)).first->second;
}

vk::GpuBuffer& TransientPool::buffer(const std::string& name, VkDeviceSize size, VkBufferUsageFlags usage) {
    bufferUsed_[name] = frame_;
    auto it = buffers_.find(name);
    if (it != buffers_.end()) {
        if (it->second.size() == size && (bufferUsage_[name] & usage) == usage) return it->second;
        usage |= bufferUsage_[name];
        retire(std::move(it->second));
        buffers_.erase(it);
    }
    bufferUsage_[name] = usage;
    return buffers_
        .emplace(name, vk::GpuBuffer(context_.device(), context_.allocator(), size, usage, vk::MemoryUse::DeviceLocal, name))
        .first->second;
}

} // namespace sw::graph
