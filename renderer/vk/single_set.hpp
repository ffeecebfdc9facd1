#pragma once
// A pass that binds one descriptor set it owns (the overlay, a post effect): the set's
// layout, a pool just big enough for it, the set itself, and a pipeline layout of that
// set and one push-constant range.
#include "device.hpp"

#include <span>

namespace sw::vk {

struct SingleSet {
    DescriptorSetLayout setLayout;
    DescriptorPool pool;
    VkDescriptorSet set = VK_NULL_HANDLE;
    PipelineLayout pipelineLayout;

    SingleSet() = default;
    // Combined image samplers only (all these passes read); `name` names the set. The
    // pipeline layout puts `before` (sets the pass shares with others, bound by them)
    // ahead of it, so the set's number is before.size().
    SingleSet(const Device& device, std::span<const VkDescriptorSetLayoutBinding> bindings,
              const VkPushConstantRange& push, const char* name, std::span<const VkDescriptorSetLayout> before = {});
};

} // namespace sw::vk
