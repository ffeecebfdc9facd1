#pragma once
// A descriptor pool and the sets allocated from it, which it frees when it goes. The sets'
// debug names are forgotten first: lavapipe and the validation layer keep an object's
// name until told, and a set freed with its pool never tells them (every presentation
// left about 1.3 KiB of names behind that way: docs/reliability.md, "The soak").
#include "device.hpp"

#include <span>
#include <string>
#include <vector>

namespace sw::vk {

class PooledSets {
public:
    PooledSets() = default;
    // A pool just big enough for `sizes` holding one set of each of `layouts`; `name` names the pool.
    PooledSets(const Device& device, std::span<const VkDescriptorPoolSize> sizes,
               std::span<const VkDescriptorSetLayout> layouts, const std::string& name);
    PooledSets(const PooledSets&) = delete;
    PooledSets& operator=(const PooledSets&) = delete;
    PooledSets(PooledSets&& other) noexcept;
    PooledSets& operator=(PooledSets&& other) noexcept;
    ~PooledSets() { release(); }

    VkDescriptorSet operator[](size_t i) const { return sets_[i]; }
    const VkDescriptorSet& at(size_t i) const { return sets_.at(i); }
    size_t size() const { return sets_.size(); }

private:
    void release(); // the names, then the pool (and with it the sets)

    VkDevice device_ = VK_NULL_HANDLE;
    DescriptorPool pool_;
    std::vector<VkDescriptorSet> sets_;
};

} // namespace sw::vk
