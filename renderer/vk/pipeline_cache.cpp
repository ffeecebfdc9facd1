#include "pipeline_cache.hpp"

#include "check.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <vector>

#include <unistd.h>

namespace sw::vk {
namespace {

// Our own header in front of the driver's blob (the driver's header has no
// driverVersion), and after the blob an FNV-1a checksum of the header and the blob: a
// driver is not asked to survive a damaged blob.
struct CacheHeader {
    uint32_t magic = 0x32435053; // "SPC2": the second layout, with the checksum
    uint32_t vendorID = 0;
    uint32_t deviceID = 0;
    uint32_t driverVersion = 0;
    uint8_t uuid[VK_UUID_SIZE]{};
    uint64_t dataSize = 0;
};

CacheHeader headerFor(const VkPhysicalDeviceProperties& p) {
    CacheHeader header;
    header.vendorID = p.vendorID;
    header.deviceID = p.deviceID;
    header.driverVersion = p.driverVersion;
    std::memcpy(header.uuid, p.pipelineCacheUUID, VK_UUID_SIZE);
    return header;
}

bool sameDevice(const CacheHeader& a, const CacheHeader& b) {
    return a.magic == b.magic && a.vendorID == b.vendorID && a.deviceID == b.deviceID &&
           a.driverVersion == b.driverVersion && std::memcmp(a.uuid, b.uuid, VK_UUID_SIZE) == 0;
}

uint64_t checksum(const CacheHeader& header, const std::vector<char>& data) {
    uint64_t hash = 1469598103934665603ull;
    const auto add = [&](const char* bytes, size_t size) {
        for (size_t i = 0; i < size; ++i) {
            hash ^= static_cast<unsigned char>(bytes[i]);
            hash *= 1099511628211ull;
        }
    };
    add(reinterpret_cast<const char*>(&header), sizeof header);
    add(data.data(), data.size());
    return hash;
}

// The blob of `file` for `device`, or nothing: no file, a whole file for another device or
// driver (quietly: a driver update makes that every time), or a damaged file, header
// included (with a warning naming it).
std::vector<char> readBlob(const std::filesystem::path& file, const CacheHeader& device) {
    std::error_code error;
    if (file.empty() || !std::filesystem::exists(file, error)) return {};
    const auto damaged = [&](const char* problem) {
        std::fprintf(stderr, "warning: %s: %s; the pipeline cache starts empty\n", file.string().c_str(), problem);
        return std::vector<char>{};
    };
    std::ifstream in(file, std::ios::binary);
    CacheHeader stored;
    if (!in.read(reinterpret_cast<char*>(&stored), sizeof stored)) return damaged("shorter than its header");
    if (stored.magic != device.magic) return damaged("not a pipeline cache of this version");
    const uintmax_t size = std::filesystem::file_size(file, error);
    if (error || stored.dataSize >= (256u << 20) || size != sizeof stored + stored.dataSize + sizeof(uint64_t))
        return damaged("a damaged cache (its size)");
    std::vector<char> data(stored.dataSize);
    uint64_t sum = 0;
    if (!in.read(data.data(), static_cast<std::streamsize>(data.size())) || !in.read(reinterpret_cast<char*>(&sum), sizeof sum))
        return damaged("cannot be read");
    if (sum != checksum(stored, data)) return damaged("a damaged cache (its checksum)");
    // Whole and for another device or driver: the checksum covers the header, so this is
    // a file written elsewhere (or before a driver update), not damage.
    if (!sameDevice(stored, device)) return {};
    return data;
}

} // namespace

PipelineCache::PipelineCache(const Device& device, std::filesystem::path file) : device_(device), file_(std::move(file)) {
    const std::vector<char> data = readBlob(file_, headerFor(device.properties()));
    VkPipelineCacheCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
    info.initialDataSize = data.size();
    info.pInitialData = data.empty() ? nullptr : data.data();
    VkPipelineCache cache = VK_NULL_HANDLE;
    check(vkCreatePipelineCache(device.get(), &info, nullptr, &cache), "vkCreatePipelineCache");
    cache_ = PipelineCacheHandle(device.get(), cache);
    device.setName(cache, "pipeline cache");
    loaded_ = !data.empty();
}

PipelineCache::~PipelineCache() {
    try {
        save();
    } catch (...) {
        // A cache that cannot be saved only costs time on the next start.
    }
}

void PipelineCache::save() const {
    if (file_.empty() || !cache_) return;
    size_t size = 0;
    check(vkGetPipelineCacheData(device_.get(), cache_.get(), &size, nullptr), "vkGetPipelineCacheData");
    std::vector<char> data(size);
    check(vkGetPipelineCacheData(device_.get(), cache_.get(), &size, data.data()), "vkGetPipelineCacheData");
    CacheHeader header = headerFor(device_.properties());
    header.dataSize = size;
    std::error_code error;
    const auto unwritable = [&](const std::string& why) {
        std::fprintf(stderr, "warning: %s: the pipeline cache cannot be written (%s); pipelines are built anew next run\n",
                     file_.string().c_str(), why.c_str());
    };
    std::filesystem::create_directories(file_.parent_path(), error);
    if (error) return unwritable(error.message());
    const auto temp = file_.string() + ".tmp-" + std::to_string(::getpid()); // processes may share the folder
    {
        errno = 0; // what the failing write sets, not an older call
        std::ofstream out(temp, std::ios::binary);
        const uint64_t sum = checksum(header, data);
        out.write(reinterpret_cast<const char*>(&header), sizeof header);
        out.write(data.data(), static_cast<std::streamsize>(size));
        out.write(reinterpret_cast<const char*>(&sum), sizeof sum);
        out.close();
        if (!out) {
            const int reason = errno;
            std::filesystem::remove(temp, error);
            return unwritable(reason ? std::strerror(reason) : "the write failed");
        }
    }
    std::filesystem::rename(temp, file_, error); // atomic: a reader never sees half a file
    if (error) {
        unwritable(error.message());
        std::filesystem::remove(temp, error);
    }
}

} // namespace sw::vk
