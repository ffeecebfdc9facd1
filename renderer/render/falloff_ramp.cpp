#include "falloff_ramp.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <stdexcept>
#include <string>

namespace sw::render {

std::vector<float> falloffRampIntensities() {
    std::vector<float> intensities(kFalloffRampWidth);
    for (uint32_t x = 0; x < kFalloffRampWidth; ++x) {
        const float u = (static_cast<float>(x) + 0.5f) / static_cast<float>(kFalloffRampWidth);
        float value = kRampBands[0].intensity;
        for (size_t band = 1; band < kRampBands.size(); ++band) {
            const float blend = std::clamp((u - kRampBands[band].start) / kRampSoftness + 0.5f, 0.0f, 1.0f);
            value += (kRampBands[band].intensity - kRampBands[band - 1].intensity) * blend;
        }
        intensities[x] = value;
    }
    return intensities;
}

vk::GpuImage createFalloffRamp(vk::Context& context) {
    const auto& device = context.device();
    vk::ImageDesc desc;
    desc.format = VK_FORMAT_R8G8B8A8_SRGB; // the shader reads linear light
    desc.width = kFalloffRampWidth;
    desc.height = 1;
    desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    vk::GpuImage image(device, context.allocator(), desc, "falloff ramp");
    std::vector<uint8_t> texels;
    for (float linear : falloffRampIntensities()) {
        const float encoded = linear <= 0.0031308f ? linear * 12.92f : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
        const auto byte = static_cast<uint8_t>(std::lround(std::clamp(encoded, 0.0f, 1.0f) * 255.0f));
        texels.insert(texels.end(), {byte, byte, byte, 255});
    }
    const std::span<const std::byte> level = std::as_bytes(std::span<const uint8_t>(texels));
    context.uploader().toImage(image, std::span<const std::span<const std::byte>>(&level, 1));
    context.uploader().flush();
    return image;
}

} // namespace sw::render
