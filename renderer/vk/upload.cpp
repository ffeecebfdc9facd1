#include "upload.hpp"

#include "barrier.hpp"

#include <algorithm>
#include <cstring>

namespace sw::vk {

Uploader::Uploader(const Device& device, Allocator& allocator)
    : device_(device), allocator_(allocator), commands_(device) {}

VkDeviceSize Uploader::stage(std::span<const std::byte> data) {
    // 16-byte alignment satisfies every texel size and optimalBufferCopyOffsetAlignment we use.
    const VkDeviceSize offset = (pending_.size() + 15) / 16 * 16;
    pending_.resize(offset + data.size());
    std::memcpy(pending_.data() + offset, data.data(), data.size());
    return offset;
}

void Uploader::toBuffer(const GpuBuffer& destination, std::span<const std::byte> data, VkDeviceSize offset) {
    if (data.empty()) return;
    bufferCopies_.push_back({destination.get(), offset, stage(data), data.size()});
}

void Uploader::toImage(const GpuImage& destination, std::span<const std::span<const std::byte>> mips) {
    ImageCopy copy{&destination, {}};
    uint32_t width = destination.desc().width, height = destination.desc().height;
    for (uint32_t level = 0; level < mips.size(); ++level) {
        VkBufferImageCopy region{};
        region.bufferOffset = stage(mips[level]);
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, 1};
        region.imageExtent = {width, height, level == 0 ? destination.desc().depth : 1};
        copy.regions.push_back(region);
        width = width > 1 ? width / 2 : 1;
        height = height > 1 ? height / 2 : 1;
    }
    imageCopies_.push_back(std::move(copy));
}

void Uploader::toCubeImage(const GpuImage& destination, std::span<const std::span<const std::byte>, 6> faces) {
    ImageCopy copy{&destination, {}};
    for (uint32_t face = 0; face < 6; ++face) {
        VkBufferImageCopy region{};
        region.bufferOffset = stage(faces[face]);
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, face, 1};
        region.imageExtent = {destination.desc().width, destination.desc().height, 1};
        copy.regions.push_back(region);
    }
    imageCopies_.push_back(std::move(copy));
}

void Uploader::flush() {
    if (pending_.empty() && imageCopies_.empty()) return;
    GpuBuffer staging(device_, allocator_, std::max<VkDeviceSize>(pending_.size(), 16), VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                      MemoryUse::HostUpload, "staging");
    std::memcpy(staging.mapped(), pending_.data(), pending_.size());
    staging.flush(device_);

    commands_.run([&](VkCommandBuffer cmd) {
        for (const auto& copy : bufferCopies_) {
            VkBufferCopy region{copy.stagingOffset, copy.offset, copy.size};
            vkCmdCopyBuffer(cmd, staging.get(), copy.buffer, 1, &region);
        }
        for (const auto& copy : imageCopies_) {
            const VkImage image = copy.image->get();
            imageBarrier(device_, cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, {},
                         {VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT});
            vkCmdCopyBufferToImage(cmd, staging.get(), image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                   static_cast<uint32_t>(copy.regions.size()), copy.regions.data());
            imageBarrier(device_, cmd, image, VK_IMAGE_ASPECT_COLOR_BIT,
                         {VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT},
                         {VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                          VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
        }
        // Vertex and index buffers are read by later submissions; make the copies visible to them.
        if (!bufferCopies_.empty())
            memoryBarrier(device_, cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                          VK_PIPELINE_STAGE_2_VERTEX_INPUT_BIT | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT |
                              VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                          VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT | VK_ACCESS_2_INDEX_READ_BIT |
                              VK_ACCESS_2_UNIFORM_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
    });
    pending_.clear();
    bufferCopies_.clear();
    imageCopies_.clear();
}

} // namespace sw::vk
