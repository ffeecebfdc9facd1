#pragma once
// Every limit the loader holds a file to, in one table. A file that claims more is
// refused with the limit in the message before anything of that size is allocated: a
// few hundred bytes of JSON can claim gigabytes. docs/gltf.md lists this table
// (GltfDoc.ListsEveryLoadLimit keeps the two in step).
#include <array>
#include <cstdint>
#include <string_view>

namespace sw::scene::detail {

// tinygltf takes lengths as unsigned int; 1 GiB is far beyond any scene we render.
inline constexpr uint64_t kMaxFileBytes = uint64_t{1} << 30;
// tinygltf converts extras recursively; deeper nesting would exhaust the stack.
inline constexpr uint64_t kMaxJsonDepth = 256;
// Zeros without file bytes behind them (glTF 2.0 §3.6.2.1: an accessor without a view).
inline constexpr uint64_t kMaxElementsWithoutStorage = uint64_t{1} << 24;
// One primitive's vertices and indices: 16M and 64M, the largest meshes the renderer's
// one-draw-per-primitive path and 32-bit indices are meant for.
inline constexpr uint64_t kMaxVertices = uint64_t{1} << 24;
inline constexpr uint64_t kMaxIndices = uint64_t{1} << 26;
// Decoded images, as RGBA8: 16384 a side and 64 Mpixel (256 MiB).
inline constexpr uint64_t kMaxImageSide = 16384;
inline constexpr uint64_t kMaxImagePixels = uint64_t{1} << 26;
// Zeros that uncompressed views read from buffers without data (no uri that a decoder
// fills, or a remote one never fetched), all together: the data is not there, so a file
// is held to what an accessor without storage may claim, not to the file limit.
inline constexpr uint64_t kMaxZeroBytes = uint64_t{1} << 28;
// What the Draco primitives of a file decode to, all together: a small stream can stand
// for many bytes, and many primitives can name one stream.
inline constexpr uint64_t kMaxDecodedBytes = uint64_t{1} << 30;
inline constexpr uint64_t kMaxNodes = uint64_t{1} << 20;
inline constexpr uint64_t kMaxJoints = 1024; // per skin: the renderer's joint palette
inline constexpr uint64_t kMaxAnimationKeys = uint64_t{1} << 24; // per sampler

struct LoadLimit {
    std::string_view name; // as docs/gltf.md names it
    uint64_t value;
};

inline constexpr std::array kLoadLimits{
    LoadLimit{"file bytes (the .gltf or .glb, each .bin, each image, and all buffers without data)", kMaxFileBytes},
    LoadLimit{"JSON nesting depth", kMaxJsonDepth},
    LoadLimit{"elements of an accessor without a bufferView", kMaxElementsWithoutStorage},
    LoadLimit{"bytes read as zeros from buffers without data, all together", kMaxZeroBytes},
    LoadLimit{"vertices of a primitive", kMaxVertices},
    LoadLimit{"indices of a primitive", kMaxIndices},
    LoadLimit{"image pixels a side", kMaxImageSide},
    LoadLimit{"image pixels", kMaxImagePixels},
    LoadLimit{"bytes decoded from Draco streams, all primitives together", kMaxDecodedBytes},
    LoadLimit{"nodes", kMaxNodes},
    LoadLimit{"joints of a skin", kMaxJoints},
    LoadLimit{"keys of an animation sampler", kMaxAnimationKeys},
};

} // namespace sw::scene::detail
