#include "pooled_sets.hpp"

#include "check.hpp"

#include <utility>

namespace sw::vk {

PooledSets::PooledSets(const Device& device, std::span<const VkDescriptorPoolSize> sizes,
                       std::span<const VkDescriptorSetLayout> layouts, const std::string& name)
    : device_(device.get()) {
    VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    poolInfo.maxSets = static_cast<uint32_t>(layouts.size());
    poolInfo.poolSizeCount = static_cast<uint32_t>(sizes.size());
    poolInfo.pPoolSizes = sizes.data();
    VkDescriptorPool pool = VK_NULL_HANDLE;
    check(vkCreateDescriptorPool(device.get(), &poolInfo, nullptr, &pool), "vkCreateDescriptorPool");
    pool_ = DescriptorPool(device.get(), pool);
    device.setName(pool, name);
    std::vector<VkDescriptorSet> sets(layouts.size(), VK_NULL_HANDLE);
    VkDescriptorSetAllocateInfo allocate{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    allocate.descriptorPool = pool;
    allocate.descriptorSetCount = static_cast<uint32_t>(layouts.size());
    allocate.pSetLayouts = layouts.data();
    check(vkAllocateDescriptorSets(device.get(), &allocate, sets.data()), "vkAllocateDescriptorSets");
    sets_ = std::move(sets); // only sets that exist are ever named and forgotten
}

PooledSets::PooledSets(PooledSets&& other) noexcept
    : device_(std::exchange(other.device_, VK_NULL_HANDLE)), pool_(std::move(other.pool_)),
      sets_(std::exchange(other.sets_, {})) {}

PooledSets& PooledSets::operator=(PooledSets&& other) noexcept {
    if (this != &other) {
        release();
        device_ = std::exchange(other.device_, VK_NULL_HANDLE);
        pool_ = std::move(other.pool_);
        sets_ = std::exchange(other.sets_, {});
    }
    return *this;
}

void PooledSets::release() {
    for (const VkDescriptorSet set : sets_)
        detail::forgetObjectName(device_, VK_OBJECT_TYPE_DESCRIPTOR_SET, reinterpret_cast<uint64_t>(set));
    sets_.clear();
    pool_.reset();
}

} // namespace sw::vk
