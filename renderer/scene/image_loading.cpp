#include "image_loading.hpp"

#include "checked_math.hpp"
#include "load_context.hpp"
#include "webp_images.hpp"

#include <stb/stb_image.h>

#include <cstring>
#include <limits>

namespace sw::scene::detail {

bool loadImageChecked(tinygltf::Image* image, int imageIndex, std::string* err, std::string* warn, int requiredWidth,
                      int requiredHeight, const unsigned char* bytes, int size, void* userData) {
    auto& state = *static_cast<ImageLoadState*>(userData);
    const std::string element = elementName("images", static_cast<std::size_t>(imageIndex));
    auto reject = [&](const std::string& problem) {
        if (state.failure.empty()) state.failure = element + ": " + problem;
        if (err) *err += element + ": " + problem + "\n";
        return false;
    };

    // tinygltf hands us &buffer.data[view.byteOffset] with view.byteLength and has
    // not checked that the view lies inside the buffer: check before reading a byte.
    if (image->bufferView >= 0 && state.model) {
        const auto& views = state.model->bufferViews;
        const auto viewIndex = static_cast<std::size_t>(image->bufferView);
        if (viewIndex >= views.size()) return reject("bufferView " + std::to_string(viewIndex) + " out of range");
        const auto& view = views[viewIndex];
        if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= state.model->buffers.size()) {
            return reject("bufferView " + std::to_string(viewIndex) + " names missing buffer " +
                          std::to_string(view.buffer));
        }
        const auto bufferSize = state.model->buffers[static_cast<std::size_t>(view.buffer)].data.size();
        const auto end = checkedAdd(view.byteOffset, view.byteLength);
        if (!end || *end > bufferSize) {
            return reject("bufferView " + std::to_string(viewIndex) + " (offset " + std::to_string(view.byteOffset) +
                          ", length " + std::to_string(view.byteLength) + ") exceeds buffer " +
                          std::to_string(view.buffer) + " (" + std::to_string(bufferSize) + " bytes)");
        }
        if (view.byteLength > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
            return reject("image data of " + std::to_string(view.byteLength) + " bytes is too large");
        }
    }
    if (bytes == nullptr || size <= 0) return reject("image data is empty");

    // What cannot be decoded is skipped, not refused: the rest of the file still draws.
    auto skip = [&](const std::string& problem) {
        state.undecodable[imageIndex] = problem;
        return true;
    };
    if (looksLikeWebp(bytes, static_cast<std::size_t>(size))) {
        std::string problem;
        switch (decodeWebp(bytes, static_cast<std::size_t>(size), *image, problem)) {
        case WebpResult::Decoded: return true;
        case WebpResult::Undecodable: return skip(problem);
        case WebpResult::TooLarge: return reject(problem);
        }
    }
    int width = 0, height = 0, channels = 0;
    if (!stbi_info_from_memory(bytes, size, &width, &height, &channels)) {
        const char* reason = stbi_failure_reason();
        return skip(std::string("cannot decode image data (") + (reason ? reason : "unknown format") + ")");
    }
    if (width <= 0 || height <= 0 || uint64_t(width) > kMaxImageSide || uint64_t(height) > kMaxImageSide ||
        uint64_t(width) * uint64_t(height) > kMaxImagePixels) {
        return reject("image size " + std::to_string(width) + "x" + std::to_string(height) +
                      " exceeds the limit (" + std::to_string(kMaxImageSide) + " per side, " +
                      std::to_string(kMaxImagePixels) + " pixels)");
    }

    // Decoding proper stays with tinygltf's stb_image loader. Without user data it
    // uses its defaults, which expand every image to 4 channels (8 or 16 bits).
    std::string decodeError;
    if (!tinygltf::LoadImageData(image, imageIndex, &decodeError, warn, requiredWidth, requiredHeight, bytes, size,
                                 nullptr)) {
        const char* reason = stbi_failure_reason();
        std::string problem = "cannot decode image data";
        if (reason) problem += std::string(" (") + reason + ")";
        return skip(problem);
    }
    return true;
}

Image whiteImage() {
    Image image;
    image.width = image.height = 1;
    image.rgba8 = {255, 255, 255, 255};
    return image;
}

bool convertToRgba8(const tinygltf::Image& source, Image& target, std::string& problem) {
    if (source.width <= 0 || source.height <= 0) {
        problem = "image has no pixels";
        return false;
    }
    const int channels = source.component;
    if (channels < 1 || channels > 4) {
        problem = "unsupported channel count " + std::to_string(channels);
        return false;
    }
    if (source.bits != 8 && source.bits != 16) {
        problem = "unsupported bit depth " + std::to_string(source.bits);
        return false;
    }
    const uint64_t pixels = uint64_t(source.width) * uint64_t(source.height);
    const uint64_t bytesPerChannel = static_cast<uint64_t>(source.bits / 8);
    const uint64_t expected = pixels * uint64_t(channels) * bytesPerChannel;
    if (source.image.size() != expected) {
        problem = "decoded data has " + std::to_string(source.image.size()) + " bytes, expected " +
                  std::to_string(expected);
        return false;
    }

    target.name = source.name;
    target.width = static_cast<uint32_t>(source.width);
    target.height = static_cast<uint32_t>(source.height);
    target.rgba8.assign(static_cast<std::size_t>(pixels * 4), 255);

    auto channelValue = [&](uint64_t pixel, int channel) -> uint8_t {
        const uint64_t index = (pixel * uint64_t(channels) + uint64_t(channel)) * bytesPerChannel;
        if (bytesPerChannel == 1) return source.image[index];
        // 16-bit samples are in host order as stb_image wrote them; keep the high byte.
        uint16_t sample = 0;
        std::memcpy(&sample, &source.image[index], sizeof(sample));
        return static_cast<uint8_t>(sample >> 8);
    };
    for (uint64_t p = 0; p < pixels; ++p) {
        uint8_t* out = &target.rgba8[p * 4];
        switch (channels) {
        case 1: // grey
            out[0] = out[1] = out[2] = channelValue(p, 0);
            break;
        case 2: // grey + alpha
            out[0] = out[1] = out[2] = channelValue(p, 0);
            out[3] = channelValue(p, 1);
            break;
        default: // RGB or RGBA; alpha stays 255 for RGB
            for (int c = 0; c < channels; ++c) out[c] = channelValue(p, c);
            break;
        }
    }
    return true;
}

} // namespace sw::scene::detail
