#pragma once
// Compute pipelines whose only resources are storage buffers and one push-constant
// block: one set layout, one pool and one set that binds the buffers in order.
#include "context.hpp"
#include "pooled_sets.hpp"

#include <string>
#include <vector>

namespace sw::vk {

// Storage buffers 0..count-1 in set 0, visible to compute, plus `pushConstantBytes` of
// push constants; the descriptor set is written once, at construction.
class StorageBufferSet {
public:
    // The layouts come from the context's store; the pool and the set are this object's.
    StorageBufferSet(Context& context, const std::vector<VkBuffer>& buffers, uint32_t pushConstantBytes,
                     const std::string& name);

    VkPipelineLayout layout() const { return layout_.get(); }
    VkDescriptorSet set() const { return set_[0]; }

private:
    StoredSetLayout setLayout_;
    StoredPipelineLayout layout_;
    PooledSets set_; // one
};

// The context's store keeps it: the same layout and code again get the same pipeline.
StoredPipeline createComputePipeline(Context& context, VkPipelineLayout layout, const std::vector<uint32_t>& spirv,
                                     const std::string& name);

// Every compute or transfer write before it is visible to every compute, transfer and
// indirect-command read or write after it. For chains of passes that each depend on
// the one before, where nothing finer would let work overlap.
void computeChainBarrier(const Device& device, VkCommandBuffer cmd);

} // namespace sw::vk
