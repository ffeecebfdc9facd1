#include "normalization_cube.hpp"

#include <cmath>

namespace sw::render {

std::array<float, 3> cubeTexelDirection(uint32_t face, uint32_t x, uint32_t y, uint32_t size) {
    // Texel centre in [-1, 1] of the face's (s, t) coordinates.
    const float s = (static_cast<float>(x) + 0.5f) / static_cast<float>(size) * 2.0f - 1.0f;
    const float t = (static_cast<float>(y) + 0.5f) / static_cast<float>(size) * 2.0f - 1.0f;
    // The major axis and the (sc, tc) mapping of the Vulkan specification's cube map table.
    float v[3];
    switch (face) {
    case 0: v[0] = 1; v[1] = -t; v[2] = -s; break;  // +X: sc = -z, tc = -y
    case 1: v[0] = -1; v[1] = -t; v[2] = s; break;  // -X: sc = +z, tc = -y
    case 2: v[0] = s; v[1] = 1; v[2] = t; break;    // +Y: sc = +x, tc = +z
    case 3: v[0] = s; v[1] = -1; v[2] = -t; break;  // -Y: sc = +x, tc = -z
    case 4: v[0] = s; v[1] = -t; v[2] = 1; break;   // +Z: sc = +x, tc = -y
    default: v[0] = -s; v[1] = -t; v[2] = -1; break; // -Z: sc = -x, tc = -y
    }
    const float length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    return {v[0] / length, v[1] / length, v[2] / length};
}

std::array<std::vector<uint8_t>, 6> normalizationCubeFaces(uint32_t size) {
    std::array<std::vector<uint8_t>, 6> faces;
    for (uint32_t face = 0; face < 6; ++face) {
        faces[face].resize(size_t{size} * size * 4);
        for (uint32_t y = 0; y < size; ++y)
            for (uint32_t x = 0; x < size; ++x) {
                const auto d = cubeTexelDirection(face, x, y, size);
                uint8_t* texel = &faces[face][(size_t{y} * size + x) * 4];
                for (int c = 0; c < 3; ++c) texel[c] = static_cast<uint8_t>(std::lround((d[static_cast<size_t>(c)] * 0.5f + 0.5f) * 255.0f));
                texel[3] = 255;
            }
    }
    return faces;
}

vk::GpuImage createNormalizationCube(vk::Context& context, uint32_t size) {
    vk::ImageDesc desc;
    desc.format = VK_FORMAT_R8G8B8A8_UNORM;
    desc.width = desc.height = size;
    desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    desc.cube = true;
    vk::GpuImage image(context.device(), context.allocator(), desc, "normalization cube map");
    const auto faces = normalizationCubeFaces(size);
    std::array<std::span<const std::byte>, 6> spans;
    for (size_t f = 0; f < 6; ++f) spans[f] = std::as_bytes(std::span<const uint8_t>(faces[f]));
    context.uploader().toCubeImage(image, spans);
    context.uploader().flush();
    return image;
}

} // namespace sw::render
