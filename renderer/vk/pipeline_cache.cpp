#include "pipeline_cache.hpp"

#include "check.hpp"

#include <cstring>
#include <fstream>
#include <vector>

namespace sw::vk {
namespace {

// Our own header in front of the driver's blob: the driver's header has no driverVersion.
struct CacheHeader {
    uint32_t magic = 0x53575043; // "SWPC"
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

} // namespace

PipelineCache::PipelineCache(const Device& device, std::filesystem::path file) : device_(device), file_(std::move(file)) {
    std::vector<char> data;
    if (!file_.empty()) {
        std::ifstream in(file_, std::ios::binary);
        CacheHeader stored;
        if (in.read(reinterpret_cast<char*>(&stored), sizeof stored) &&
            sameDevice(stored, headerFor(device.properties())) && stored.dataSize < (256u << 20)) {
            data.resize(stored.dataSize);
            if (!in.read(data.data(), static_cast<std::streamsize>(data.size()))) data.clear();
        }
    }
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
    std::filesystem::create_directories(file_.parent_path(), error);
    const auto temp = file_.string() + ".tmp";
    {
        std::ofstream out(temp, std::ios::binary);
        out.write(reinterpret_cast<const char*>(&header), sizeof header);
        out.write(data.data(), static_cast<std::streamsize>(size));
        if (!out) return;
    }
    std::filesystem::rename(temp, file_, error);
}

} // namespace sw::vk
