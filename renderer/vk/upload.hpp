#pragma once
// Staging uploads: copies are gathered, then one staging buffer and one submission
// carry them all to device-local memory.
#include "commands.hpp"
#include "resources.hpp"

#include <span>
#include <vector>

namespace sw::vk {

class Uploader {
public:
    Uploader(const Device& device, Allocator& allocator);

    void toBuffer(const GpuBuffer& destination, std::span<const std::byte> data, VkDeviceSize offset = 0);
    // `mips` holds every level, largest first, tightly packed (a 3D image: one level, all
    // its slices); the image ends in
    // SHADER_READ_ONLY_OPTIMAL for fragment-shader sampling.
    void toImage(const GpuImage& destination, std::span<const std::span<const std::byte>> mips);

    // The six faces of a one-level cube map, +X, -X, +Y, -Y, +Z, -Z.
    void toCubeImage(const GpuImage& destination, std::span<const std::span<const std::byte>, 6> faces);

    // Submits everything gathered so far and waits for it.
    void flush();

private:
    struct BufferCopy { VkBuffer buffer; VkDeviceSize offset; VkDeviceSize stagingOffset; VkDeviceSize size; };
    struct ImageCopy { const GpuImage* image; std::vector<VkBufferImageCopy> regions; };

    VkDeviceSize stage(std::span<const std::byte> data);

    const Device& device_;
    Allocator& allocator_;
    OneShotCommands commands_;
    std::vector<std::byte> pending_;
    std::vector<BufferCopy> bufferCopies_;
    std::vector<ImageCopy> imageCopies_;
};

} // namespace sw::vk
