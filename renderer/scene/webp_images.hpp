#pragma once
// WebP images (EXT_texture_webp, or a WebP in any image's bytes), decoded by Debian's
// libwebp to RGBA8. stb_image reads no WebP; images are told apart by their bytes.
#include <cstdint>
#include <string>

namespace tinygltf {
struct Image;
}

namespace sw::scene::detail {

inline constexpr const char* kWebpExtension = "EXT_texture_webp";

// "RIFF", a length, "WEBP": the container every WebP file starts with.
bool looksLikeWebp(const unsigned char* bytes, std::size_t size);

enum class WebpResult { Decoded, Undecodable, TooLarge };

// Decodes into image (width, height, 4 components of 8 bits). TooLarge when the size
// the header gives exceeds the image limits (load_limits.hpp), checked before decoding;
// `problem` says why whenever the result is not Decoded.
WebpResult decodeWebp(const unsigned char* bytes, std::size_t size, tinygltf::Image& image, std::string& problem);

} // namespace sw::scene::detail
