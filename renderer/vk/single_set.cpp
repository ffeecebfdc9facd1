#include "single_set.hpp"

#include "check.hpp"

#include <vector>

namespace sw::vk {

SingleSet::SingleSet(const Device& device, std::span<const VkDescriptorSetLayoutBinding> bindings,
                     const VkPushConstantRange& push, const char* name, std::span<const VkDescriptorSetLayout> before) {
    VkDescriptorSetLayoutCreateInfo setInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    setInfo.bindingCount = static_cast<uint32_t>(bindings.size());
    setInfo.pBindings = bindings.data();
    VkDescriptorSetLayout layout = VK_NULL_HANDLE;
    check(vkCreateDescriptorSetLayout(device.get(), &setInfo, nullptr, &layout), "vkCreateDescriptorSetLayout");
    setLayout = DescriptorSetLayout(device.get(), layout);
    const VkDescriptorPoolSize poolSize{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, static_cast<uint32_t>(bindings.size())};
    VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    poolInfo.maxSets = 1;
    poolInfo.poolSizeCount = 1;
    poolInfo.pPoolSizes = &poolSize;
    VkDescriptorPool descriptorPool = VK_NULL_HANDLE;
    check(vkCreateDescriptorPool(device.get(), &poolInfo, nullptr, &descriptorPool), "vkCreateDescriptorPool");
    pool = DescriptorPool(device.get(), descriptorPool);
    VkDescriptorSetAllocateInfo allocate{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    allocate.descriptorPool = descriptorPool;
    allocate.descriptorSetCount = 1;
    allocate.pSetLayouts = &layout;
    check(vkAllocateDescriptorSets(device.get(), &allocate, &set), "vkAllocateDescriptorSets");
    device.setName(set, name);
    std::vector<VkDescriptorSetLayout> sets(before.begin(), before.end());
    sets.push_back(layout);
    VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layoutInfo.setLayoutCount = static_cast<uint32_t>(sets.size());
    layoutInfo.pSetLayouts = sets.data();
    layoutInfo.pushConstantRangeCount = 1;
    layoutInfo.pPushConstantRanges = &push;
    VkPipelineLayout pipeline = VK_NULL_HANDLE;
    check(vkCreatePipelineLayout(device.get(), &layoutInfo, nullptr, &pipeline), "vkCreatePipelineLayout");
    pipelineLayout = PipelineLayout(device.get(), pipeline);
}

} // namespace sw::vk
