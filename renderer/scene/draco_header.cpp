#include "draco_header.hpp"

#include <cstring>

namespace sw::scene::detail {
namespace {

// Bitstream 2.2's header (Draco's draco_types.h and point_cloud_decoder.cc).
constexpr std::size_t kMagicBytes = 5; // "DRACO"
constexpr uint8_t kMajorVersion = 2;
constexpr uint8_t kMinorVersion = 2;
constexpr uint8_t kTriangularMesh = 1;
constexpr uint8_t kSequentialMethod = 0;
constexpr uint8_t kEdgebreakerMethod = 1;
constexpr uint16_t kMetadataFlag = 0x8000;

struct Reader {
    const unsigned char* bytes;
    std::size_t size;
    std::size_t at = 0;

    std::optional<uint8_t> byte() {
        if (at >= size) return std::nullopt;
        return bytes[at++];
    }
    // Draco's varint: 7 bits a byte, least significant first, at most 5 bytes for 32 bits.
    std::optional<uint64_t> varint() {
        uint64_t value = 0;
        for (int shift = 0; shift < 35; shift += 7) {
            const auto next = byte();
            if (!next) return std::nullopt;
            value |= uint64_t(*next & 0x7F) << shift;
            if (!(*next & 0x80)) return value;
        }
        return std::nullopt;
    }
};

} // namespace

std::optional<DracoCounts> readDracoCounts(const unsigned char* bytes, std::size_t size, std::string& problem) {
    Reader reader{bytes, size};
    const auto cutShort = [&]() -> std::optional<DracoCounts> {
        problem = "the Draco header is cut short";
        return std::nullopt;
    };
    if (size < kMagicBytes || std::memcmp(bytes, "DRACO", kMagicBytes) != 0) {
        problem = "not a Draco stream (no 'DRACO' magic)";
        return std::nullopt;
    }
    reader.at = kMagicBytes;
    const auto major = reader.byte(), minor = reader.byte(), type = reader.byte(), method = reader.byte();
    const auto flagsLow = reader.byte(), flagsHigh = reader.byte();
    if (!flagsHigh) return cutShort();
    if (*major != kMajorVersion || *minor != kMinorVersion) {
        problem = "Draco bitstream " + std::to_string(*major) + "." + std::to_string(*minor) +
                  ", not the 2.2 that KHR_draco_mesh_compression names";
        return std::nullopt;
    }
    if (*type != kTriangularMesh) {
        problem = "a Draco point cloud, not a triangle mesh";
        return std::nullopt;
    }
    if ((uint16_t(*flagsLow) | uint16_t(*flagsHigh) << 8) & kMetadataFlag) {
        problem = "the Draco stream carries metadata, which is not read here";
        return std::nullopt;
    }
    DracoCounts counts;
    if (*method == kSequentialMethod) {
        const auto faces = reader.varint(), points = reader.varint();
        if (!points) return cutShort();
        counts = {*faces, *points};
    } else if (*method == kEdgebreakerMethod) {
        const auto traversal = reader.byte();
        const auto vertices = reader.varint(), faces = reader.varint();
        if (!traversal || !faces) return cutShort();
        counts = {*faces, *vertices};
    } else {
        problem = "Draco method " + std::to_string(*method) + ", neither sequential (0) nor Edgebreaker (1)";
        return std::nullopt;
    }
    return counts;
}

} // namespace sw::scene::detail
