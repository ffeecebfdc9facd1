#include "light_volume.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sw::render {

std::vector<uint16_t> lightVolumeTexels(uint32_t size) {
    std::vector<uint16_t> texels(size_t{size} * size * size * 2);
    const float near2 = kLightVolumeNearFraction * kLightVolumeNearFraction;
    for (uint32_t z = 0; z < size; ++z)
        for (uint32_t y = 0; y < size; ++y)
            for (uint32_t x = 0; x < size; ++x) {
                auto axis = [&](uint32_t i) { return (static_cast<float>(i) + 0.5f) / static_cast<float>(size) * 2.0f - 1.0f; };
                const float u2 = axis(x) * axis(x) + axis(y) * axis(y) + axis(z) * axis(z);
                const float window = std::clamp(1.0f - u2 * u2, 0.0f, 1.0f);
                const float falloff = window * near2 / std::max(u2, near2);
                const float perDistance = falloff * kLightVolumeNearFraction / std::sqrt(std::max(u2, near2));
                const size_t texel = ((size_t{z} * size + y) * size + x) * 2;
                texels[texel] = static_cast<uint16_t>(std::lround(falloff * 65535.0f));
                texels[texel + 1] = static_cast<uint16_t>(std::lround(perDistance * 65535.0f));
            }
    return texels;
}

float lightPassRadius(float range, float intensityCandela) {
    if (range > 0.0f) return range;
    return std::sqrt(std::max(intensityCandela, 0.0f) * 256.0f);
}

vk::GpuImage createLightVolume(vk::Context& context) {
    const auto& device = context.device();
    const VkFormatFeatureFlags needs = VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT |
                                       VK_FORMAT_FEATURE_TRANSFER_DST_BIT;
    if (!device.supportsFormat(VK_FORMAT_R16G16_UNORM, needs))
        throw std::runtime_error(std::string(device.properties().deviceName) +
                                 ": R16G16_UNORM cannot be sampled with linear filtering (the ps1.1 light volume needs it)");
    vk::ImageDesc desc;
    desc.format = VK_FORMAT_R16G16_UNORM;
    desc.width = desc.height = desc.depth = kLightVolumeSize;
    desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    vk::GpuImage image(device, context.allocator(), desc, "point light falloff volume");
    const auto texels = lightVolumeTexels(kLightVolumeSize);
    const std::span<const std::byte> level = std::as_bytes(std::span<const uint16_t>(texels));
    context.uploader().toImage(image, std::span<const std::span<const std::byte>>(&level, 1));
    context.uploader().flush();
    return image;
}

} // namespace sw::render
