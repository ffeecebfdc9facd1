#include "image_file.hpp"

#include <stb_image.h>
#include <stb_image_write.h>

#include <stdexcept>
#include <system_error>

namespace sw::render {

void writePng(const std::filesystem::path& file, const Rgba8Image& image) {
    std::error_code error;
    if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path(), error);
    const std::string temp = file.string() + ".part";
    if (!stbi_write_png(temp.c_str(), static_cast<int>(image.width), static_cast<int>(image.height), 4,
                        image.pixels.data(), static_cast<int>(image.width * 4)))
        throw std::runtime_error(file.string() + ": cannot write the PNG");
    std::filesystem::rename(temp, file, error);
    if (error) throw std::runtime_error(file.string() + ": cannot write the PNG: " + error.message());
}

Rgba8Image readPng(const std::filesystem::path& file) {
    int width = 0, height = 0, channels = 0;
    stbi_uc* data = stbi_load(file.string().c_str(), &width, &height, &channels, 4);
    if (!data) throw std::runtime_error(file.string() + ": cannot read the image: " + stbi_failure_reason());
    Rgba8Image image{static_cast<uint32_t>(width), static_cast<uint32_t>(height),
                     std::vector<uint8_t>(data, data + size_t(width) * size_t(height) * 4)};
    stbi_image_free(data);
    return image;
}

} // namespace sw::render
