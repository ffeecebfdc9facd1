#include "webp_images.hpp"

#include "load_limits.hpp"

#include <tiny_gltf.h>
#include <webp/decode.h>

#include <cstring>

namespace sw::scene::detail {

bool looksLikeWebp(const unsigned char* bytes, std::size_t size) {
    return size >= 12 && std::memcmp(bytes, "RIFF", 4) == 0 && std::memcmp(bytes + 8, "WEBP", 4) == 0;
}

WebpResult decodeWebp(const unsigned char* bytes, std::size_t size, tinygltf::Image& image, std::string& problem) {
    int width = 0, height = 0;
    if (!WebPGetInfo(bytes, size, &width, &height)) {
        problem = "cannot decode WebP data (a damaged or unsupported header)";
        return WebpResult::Undecodable;
    }
    if (width <= 0 || height <= 0 || uint64_t(width) > kMaxImageSide || uint64_t(height) > kMaxImageSide ||
        uint64_t(width) * uint64_t(height) > kMaxImagePixels) {
        problem = "image size " + std::to_string(width) + "x" + std::to_string(height) + " exceeds the limit (" +
                  std::to_string(kMaxImageSide) + " per side, " + std::to_string(kMaxImagePixels) + " pixels)";
        return WebpResult::TooLarge;
    }
    const std::size_t stride = std::size_t(width) * 4;
    std::vector<unsigned char> pixels(stride * std::size_t(height));
    if (!WebPDecodeRGBAInto(bytes, size, pixels.data(), pixels.size(), static_cast<int>(stride))) {
        problem = "cannot decode WebP data (the image data is damaged)";
        return WebpResult::Undecodable;
    }
    image.width = width;
    image.height = height;
    image.component = 4;
    image.bits = 8;
    image.pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
    image.image = std::move(pixels);
    return WebpResult::Decoded;
}

} // namespace sw::scene::detail
