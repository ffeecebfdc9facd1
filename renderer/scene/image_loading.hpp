#pragma once
// Image decoding: a tinygltf image callback that bounds-checks before decoding,
// and the conversion of whatever stb_image produced into RGBA8.
#include "load_limits.hpp"
#include "scene.hpp"

#include <tiny_gltf.h>

#include <map>
#include <string>

namespace sw::scene::detail {

// Images are decoded within kMaxImageSide and kMaxImagePixels (load_limits.hpp):
// stb_image itself accepts 2^24 a side, which would let a 100-byte file ask for terabytes.

struct ImageLoadState {
    const tinygltf::Model* model = nullptr; // the model being parsed: its buffers are filled before images
    std::string failure;                    // "images[i]: ..." of the first image that failed
    // Images whose bytes no decoder here reads (a format stb_image lacks, or damaged data),
    // by index, with the reason: the scene draws them white, as if untextured, and warns.
    std::map<int, std::string> undecodable;
};

// Signature of tinygltf::LoadImageDataFunction; user_data is an ImageLoadState.
bool loadImageChecked(tinygltf::Image* image, int imageIndex, std::string* err, std::string* warn, int requiredWidth,
                      int requiredHeight, const unsigned char* bytes, int size, void* userData);

// The stand-in for an undecodable image: one white texel.
Image whiteImage();

// Converts a decoded tinygltf image (1-4 channels, 8 or 16 bits) to RGBA8.
// Returns false when the pixel data does not match the declared size.
bool convertToRgba8(const tinygltf::Image& source, Image& target, std::string& problem);

} // namespace sw::scene::detail
