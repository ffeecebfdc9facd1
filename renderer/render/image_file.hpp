#pragma once
// PNG files for screenshots and golden images (RGBA8).
#include <cstdint>
#include <filesystem>
#include <vector>

namespace sw::render {

struct Rgba8Image {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<uint8_t> pixels;
};

// Writes atomically (temp file + rename); throws std::runtime_error naming the file.
void writePng(const std::filesystem::path& file, const Rgba8Image& image);
Rgba8Image readPng(const std::filesystem::path& file);

} // namespace sw::render
