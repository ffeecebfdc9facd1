#include "mipmaps.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace sw::render {
namespace {

const std::array<float, 256>& srgbToLinearTable() {
    static const std::array<float, 256> table = [] {
        std::array<float, 256> t{};
        for (int i = 0; i < 256; ++i) {
            const float c = static_cast<float>(i) / 255.0f;
            t[static_cast<size_t>(i)] = c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
        }
        return t;
    }();
    return table;
}

uint8_t linearToSrgb(float c) {
    c = std::clamp(c, 0.0f, 1.0f);
    const float s = c <= 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
    return static_cast<uint8_t>(std::lround(s * 255.0f));
}

} // namespace

uint32_t mipLevelCount(uint32_t width, uint32_t height) {
    uint32_t levels = 1;
    while ((width | height) > 1) {
        width = std::max(width / 2, 1u);
        height = std::max(height / 2, 1u);
        ++levels;
    }
    return levels;
}

MipChain buildMipChain(const std::vector<uint8_t>& rgba, uint32_t width, uint32_t height, bool srgb) {
    MipChain chain;
    chain.levels.push_back(rgba);
    const auto& toLinear = srgbToLinearTable();
    while ((width | height) > 1) {
        const uint32_t w = std::max(width / 2, 1u), h = std::max(height / 2, 1u);
        const auto& src = chain.levels.back();
        std::vector<uint8_t> dst(size_t{w} * h * 4);
        for (uint32_t y = 0; y < h; ++y)
            for (uint32_t x = 0; x < w; ++x)
                for (uint32_t c = 0; c < 4; ++c) {
                    float sum = 0.0f;
                    for (uint32_t dy = 0; dy < 2; ++dy)
                        for (uint32_t dx = 0; dx < 2; ++dx) {
                            const uint32_t sx = std::min(x * 2 + dx, width - 1), sy = std::min(y * 2 + dy, height - 1);
                            const uint8_t v = src[(size_t{sy} * width + sx) * 4 + c];
                            sum += (srgb && c < 3) ? toLinear[v] : static_cast<float>(v) / 255.0f;
                        }
                    const float mean = sum * 0.25f;
                    dst[(size_t{y} * w + x) * 4 + c] =
                        (srgb && c < 3) ? linearToSrgb(mean) : static_cast<uint8_t>(std::lround(mean * 255.0f));
                }
        chain.levels.push_back(std::move(dst));
        width = w;
        height = h;
    }
    return chain;
}

} // namespace sw::render
