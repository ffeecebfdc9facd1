#pragma once
// A pass that binds one descriptor set it owns (the overlay, a post effect): the set's
// layout, a pool just big enough for it, the set itself (one copy per frame in flight
// where what it names changes from frame to frame), and a pipeline layout of that set
// and one push-constant range. The two layouts are the context's store's.
#include "context.hpp"
#include "pooled_sets.hpp"

#include <span>
#include <vector>

namespace sw::vk {

struct SingleSet {
    StoredSetLayout setLayout;
    VkDescriptorSet set = VK_NULL_HANDLE; // the first copy
    StoredPipelineLayout pipelineLayout;

    SingleSet() = default;
    // Combined image samplers only (all these passes read); `name` names the set. The
    // pipeline layout puts `before` (sets the pass shares with others, bound by them)
    // ahead of it, so the set's number is before.size().
    SingleSet(Context& context, std::span<const VkDescriptorSetLayoutBinding> bindings,
              const VkPushConstantRange& push, const char* name, std::span<const VkDescriptorSetLayout> before = {},
              uint32_t copies = 1);

    // Copy `copy` rewritten to name `images` at bindings 0, 1, ..., every time: a frame in
    // flight's copy is free to rewrite once that frame's fence has signalled, so images
    // that are re-created (a resize) or differ per frame need no other tracking. (Skipping
    // the write when the handles look the same would trust a handle value that a destroyed
    // view's successor may reuse.)
    VkDescriptorSet images(const Device& device, uint32_t copy, std::span<const VkDescriptorImageInfo> images);

private:
    PooledSets copies_;
};

} // namespace sw::vk
