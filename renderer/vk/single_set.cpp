#include "single_set.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace sw::vk {

SingleSet::SingleSet(Context& context, std::span<const VkDescriptorSetLayoutBinding> bindings,
                     const VkPushConstantRange& push, const char* name, std::span<const VkDescriptorSetLayout> before,
                     uint32_t copies) {
    const Device& device = context.device();
    copies = std::max(copies, 1u);
    setLayout = context.pipelines().setLayout(bindings, std::string(name) + " layout");
    const VkDescriptorSetLayout layout = setLayout.get();
    const VkDescriptorPoolSize poolSize{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                        static_cast<uint32_t>(std::max<size_t>(bindings.size(), 1)) * copies};
    const std::vector<VkDescriptorSetLayout> layouts(copies, layout);
    copies_ = PooledSets(device, {&poolSize, 1}, layouts, std::string(name) + " pool");
    for (uint32_t c = 0; c < copies; ++c)
        device.setName(copies_[c], copies == 1 ? std::string(name) : std::string(name) + " " + std::to_string(c));
    set = copies_[0];
    std::vector<VkDescriptorSetLayout> sets(before.begin(), before.end());
    sets.push_back(layout);
    pipelineLayout = context.pipelines().pipelineLayout(sets, {&push, 1}, std::string(name) + " pipeline layout");
}

VkDescriptorSet SingleSet::images(const Device& device, uint32_t copy, std::span<const VkDescriptorImageInfo> images) {
    if (copy >= copies_.size()) throw std::out_of_range("SingleSet: copy " + std::to_string(copy) + " of " +
                                                        std::to_string(copies_.size()));
    std::vector<VkWriteDescriptorSet> writes(images.size());
    for (uint32_t i = 0; i < images.size(); ++i)
        writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, copies_[copy], i, 0, 1,
                     VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, &images[i], nullptr, nullptr};
    vkUpdateDescriptorSets(device.get(), static_cast<uint32_t>(writes.size()), writes.data(), 0, nullptr);
    return copies_[copy];
}

} // namespace sw::vk
