#pragma once
// Device memory sub-allocated from large blocks (one vkAllocateMemory per block, never
// per resource or draw). Host-visible blocks stay mapped for their whole life.
#include "device.hpp"

#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace sw::vk {

struct Allocation {
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkDeviceSize offset = 0;
    VkDeviceSize size = 0;
    void* mapped = nullptr; // non-null for host-visible memory
    uint32_t block = 0;
    bool valid() const { return memory != VK_NULL_HANDLE; }
};

struct AllocatorStats {
    uint32_t blocks = 0;
    uint32_t liveAllocations = 0;
    VkDeviceSize reservedBytes = 0;
    VkDeviceSize usedBytes = 0;
    VkDeviceSize largestFreeRange = 0; // the largest resource that fits without a new block
    uint64_t deviceAllocations = 0; // vkAllocateMemory calls so far
};

// A resource that does not fit in device memory: the message names the resource, its
// size, the heap and what this program already holds there.
class DeviceMemoryError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class Allocator {
public:
    // `heapLimit` (0: none) makes every heap look at most that large, as a smaller card's
    // would: what does not fit in it is refused by name as if the heap were full.
    explicit Allocator(const Device& device, VkDeviceSize blockSize = VkDeviceSize{64} << 20, VkDeviceSize heapLimit = 0);
    ~Allocator();
    Allocator(const Allocator&) = delete;
    Allocator& operator=(const Allocator&) = delete;

    // `what` names the resource for the error when it does not fit (DeviceMemoryError):
    // larger than its heap, or refused by the driver as out of memory.
    Allocation allocate(const VkMemoryRequirements& requirements, VkMemoryPropertyFlags required,
                        VkMemoryPropertyFlags preferred, const std::string& what);
    void free(const Allocation& allocation);
    AllocatorStats stats() const;

private:
    struct Block {
        VkDeviceMemory memory = VK_NULL_HANDLE;
        VkDeviceSize size = 0;
        uint32_t memoryType = 0;
        void* mapped = nullptr;
        std::map<VkDeviceSize, VkDeviceSize> freeRanges; // offset -> size, coalesced on free
        uint32_t live = 0;
    };
    uint32_t findMemoryType(uint32_t typeBits, VkMemoryPropertyFlags flags) const;
    bool tryAllocate(Block& block, VkDeviceSize size, VkDeviceSize alignment, VkDeviceSize& offset);
    VkDeviceSize reservedIn(uint32_t heap) const; // the blocks held from `heap`

    const Device& device_;
    VkDeviceSize blockSize_;
    VkDeviceSize granularity_;
    VkDeviceSize heapLimit_;
    std::vector<Block> blocks_;
    uint64_t deviceAllocations_ = 0;
};

} // namespace sw::vk
