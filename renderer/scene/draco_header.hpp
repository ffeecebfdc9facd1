#pragma once
// The header of a Draco mesh stream, read before libdraco sees it: libdraco sizes its
// tables from the face count the stream claims (up to 1.4 billion) before decoding a
// symbol, so 20 bytes could make it allocate tens of gigabytes. The counts are held to
// the loader's limits, and to the accessors, first.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace sw::scene::detail {

struct DracoCounts {
    uint64_t faces = 0;
    uint64_t vertices = 0; // points (sequential) or encoded vertices (Edgebreaker)
};

// The counts of a triangle mesh in bitstream 2.2 (the version KHR_draco_mesh_compression
// names), or nullopt with `problem` saying why the stream is not one we decode: another
// magic or version, a point cloud, Draco metadata, a method other than sequential or
// Edgebreaker, or a header cut short.
std::optional<DracoCounts> readDracoCounts(const unsigned char* bytes, std::size_t size, std::string& problem);

} // namespace sw::scene::detail
