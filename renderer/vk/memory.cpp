#include "memory.hpp"

#include "check.hpp"

#include <algorithm>
#include <cstdio>

namespace sw::vk {
namespace {
VkDeviceSize alignUp(VkDeviceSize value, VkDeviceSize alignment) { return (value + alignment - 1) / alignment * alignment; }

std::string mebibytes(VkDeviceSize bytes) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f MiB", static_cast<double>(bytes) / (1024.0 * 1024.0));
    return text;
}
} // namespace

VkDeviceSize Allocator::reservedIn(uint32_t heap) const {
    VkDeviceSize reserved = 0;
    for (const Block& block : blocks_)
        if (block.memory && device_.memoryProperties().memoryTypes[block.memoryType].heapIndex == heap) reserved += block.size;
    return reserved;
}

Allocator::Allocator(const Device& device, VkDeviceSize blockSize, VkDeviceSize heapLimit)
    : device_(device), blockSize_(blockSize),
      // Linear and optimal resources share blocks, so every allocation honours the granularity.
      granularity_(std::max<VkDeviceSize>(device.properties().limits.bufferImageGranularity, 16)), heapLimit_(heapLimit) {}

Allocator::~Allocator() {
    for (auto& block : blocks_)
        if (block.memory) {
            detail::forgetObjectName(device_.get(), VK_OBJECT_TYPE_DEVICE_MEMORY, reinterpret_cast<uint64_t>(block.memory));
            vkFreeMemory(device_.get(), block.memory, nullptr);
        }
}

uint32_t Allocator::findMemoryType(uint32_t typeBits, VkMemoryPropertyFlags flags) const {
    const auto& memory = device_.memoryProperties();
    for (uint32_t i = 0; i < memory.memoryTypeCount; ++i)
        if ((typeBits & (1u << i)) && (memory.memoryTypes[i].propertyFlags & flags) == flags) return i;
    return UINT32_MAX;
}

bool Allocator::tryAllocate(Block& block, VkDeviceSize size, VkDeviceSize alignment, VkDeviceSize& offset) {
    for (auto it = block.freeRanges.begin(); it != block.freeRanges.end(); ++it) {
        const VkDeviceSize start = alignUp(it->first, alignment);
        const VkDeviceSize end = it->first + it->second;
        if (start + size > end) continue;
        const VkDeviceSize rangeStart = it->first;
        block.freeRanges.erase(it);
        if (start > rangeStart) block.freeRanges[rangeStart] = start - rangeStart;
        if (start + size < end) block.freeRanges[start + size] = end - (start + size);
        offset = start;
        return true;
    }
    return false;
}

Allocation Allocator::allocate(const VkMemoryRequirements& requirements, VkMemoryPropertyFlags required,
                               VkMemoryPropertyFlags preferred, const std::string& what) {
    uint32_t type = findMemoryType(requirements.memoryTypeBits, required | preferred);
    if (type == UINT32_MAX) type = findMemoryType(requirements.memoryTypeBits, required);
    if (type == UINT32_MAX) throw std::runtime_error(what + ": no memory type fits the resource");

    const VkDeviceSize alignment = std::max(requirements.alignment, granularity_);
    const VkDeviceSize size = alignUp(requirements.size, granularity_);
    for (uint32_t i = 0; i < blocks_.size(); ++i) {
        Block& block = blocks_[i];
        VkDeviceSize offset = 0;
        if (block.memory && block.memoryType == type && tryAllocate(block, size, alignment, offset)) {
            block.live++;
            return {block.memory, offset, size, block.mapped ? static_cast<char*>(block.mapped) + offset : nullptr, i};
        }
    }

    Block block;
    block.size = std::max(blockSize_, size);
    block.memoryType = type;
    // Refused here rather than asked of the driver: an allocation past the heap is never
    // going to succeed, and some drivers abort or overcommit rather than refuse it.
    const uint32_t heap = device_.memoryProperties().memoryTypes[type].heapIndex;
    const VkDeviceSize driverHeapSize = device_.memoryProperties().memoryHeaps[heap].size;
    const VkDeviceSize heapSize = heapLimit_ ? std::min(heapLimit_, driverHeapSize) : driverHeapSize;
    const auto doesNotFit = [&](const char* why) {
        const std::string limited = heapSize < driverHeapSize ? " under the limit" : "";
        return DeviceMemoryError(what + ": " + mebibytes(requirements.size) + " of device memory " + why + " (heap " +
                                 std::to_string(heap) + " holds " + mebibytes(heapSize) + limited + ", this program has " +
                                 mebibytes(reservedIn(heap)) + " of it)");
    };
    const VkDeviceSize room = heapSize - std::min(heapSize, reservedIn(heap));
    if (size > room) throw doesNotFit("does not fit");
    block.size = std::min(block.size, room); // near the heap's end, a block just the resource's size
    VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    info.allocationSize = block.size; // what the stats count as reserved is what the driver is asked for
    info.memoryTypeIndex = type;
    const VkResult result = vkAllocateMemory(device_.get(), &info, nullptr, &block.memory);
    if (result == VK_ERROR_OUT_OF_DEVICE_MEMORY || result == VK_ERROR_OUT_OF_HOST_MEMORY)
        throw doesNotFit("could not be allocated");
    check(result, "vkAllocateMemory");
    deviceAllocations_++;
    if (device_.memoryProperties().memoryTypes[type].propertyFlags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT)
        check(vkMapMemory(device_.get(), block.memory, 0, VK_WHOLE_SIZE, 0, &block.mapped), "vkMapMemory");
    block.freeRanges[0] = block.size;
    device_.setName(block.memory, "allocator block " + std::to_string(blocks_.size()));

    // Reuse an emptied slot so block indices held by live allocations stay valid.
    auto slot = std::find_if(blocks_.begin(), blocks_.end(), [](const Block& b) { return !b.memory; });
    if (slot == blocks_.end()) slot = blocks_.insert(blocks_.end(), std::move(block));
    else *slot = std::move(block);
    const uint32_t index = static_cast<uint32_t>(slot - blocks_.begin());
    VkDeviceSize offset = 0;
    tryAllocate(*slot, size, alignment, offset);
    slot->live++;
    return {slot->memory, offset, size, slot->mapped ? static_cast<char*>(slot->mapped) + offset : nullptr, index};
}

void Allocator::free(const Allocation& allocation) {
    if (!allocation.valid() || allocation.block >= blocks_.size()) return;
    Block& block = blocks_[allocation.block];
    auto [it, inserted] = block.freeRanges.emplace(allocation.offset, allocation.size);
    if (!inserted) return; // double free: ignore rather than corrupt the free list
    auto next = std::next(it);
    if (next != block.freeRanges.end() && it->first + it->second == next->first) {
        it->second += next->second;
        block.freeRanges.erase(next);
    }
    if (it != block.freeRanges.begin()) {
        auto prev = std::prev(it);
        if (prev->first + prev->second == it->first) {
            prev->second += it->second;
            block.freeRanges.erase(it);
        }
    }
    block.live--;
}

AllocatorStats Allocator::stats() const {
    AllocatorStats stats;
    stats.deviceAllocations = deviceAllocations_;
    for (const auto& block : blocks_) {
        if (!block.memory) continue;
        stats.blocks++;
        stats.liveAllocations += block.live;
        stats.reservedBytes += block.size;
        VkDeviceSize freeBytes = 0;
        for (const auto& range : block.freeRanges) {
            freeBytes += range.second;
            stats.largestFreeRange = std::max(stats.largestFreeRange, range.second);
        }
        stats.usedBytes += block.size - freeBytes;
    }
    return stats;
}

} // namespace sw::vk
