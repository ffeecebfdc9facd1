#pragma once
// Mip chains built on the CPU with a box filter; colour data is averaged in linear
// light so sRGB textures do not darken as they shrink.
#include <cstdint>
#include <vector>

namespace sw::render {

struct MipChain {
    std::vector<std::vector<uint8_t>> levels; // RGBA8, largest first
};

MipChain buildMipChain(const std::vector<uint8_t>& rgba, uint32_t width, uint32_t height, bool srgb);
uint32_t mipLevelCount(uint32_t width, uint32_t height);

} // namespace sw::render
