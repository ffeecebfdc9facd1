#include "pipeline_store.hpp"

#include "check.hpp"

#include <stdexcept>

namespace sw::vk {

uint64_t spirvHash(std::span<const uint32_t> words) {
    // FNV-1a over the bytes, with the length: 64 bits for at most a few hundred shaders.
    uint64_t hash = 14695981039346656037ull;
    for (const uint32_t word : words)
        for (int shift = 0; shift < 32; shift += 8) hash = (hash ^ ((word >> shift) & 0xFFu)) * 1099511628211ull;
    return hash ^ words.size();
}

StoreKey& StoreKey::add(std::string_view text) {
    add(text.size());
    bytes_.append(text);
    return *this;
}

StoreKey& StoreKey::add(const ShaderCode& code) {
    if (code && code.hash == 0) throw std::logic_error("PipelineStore: a shader module without the hash of its code");
    return add(code.hash);
}

namespace {

// The handle held for `key`, else what `make` returns (an owner), held from then on; when
// `make` throws, nothing is held.
template <typename Owner, typename Make>
auto heldOrMade(std::unordered_map<std::string, Owner>& held, const std::string& key, const Make& make) {
    if (auto it = held.find(key); it != held.end()) return it->second.get();
    return held.emplace(key, make()).first->second.get();
}

} // namespace

StoredSetLayout PipelineStore::setLayout(std::span<const VkDescriptorSetLayoutBinding> bindings, const std::string& name) {
    StoreKey key("set layout");
    key.add(name);
    for (const VkDescriptorSetLayoutBinding& b : bindings) {
        if (b.pImmutableSamplers) throw std::logic_error("PipelineStore: immutable samplers in " + name);
        key.add(b.binding).add(b.descriptorType).add(b.descriptorCount).add(b.stageFlags);
    }
    return StoredSetLayout(heldOrMade(setLayouts_, key.bytes(), [&] {
        VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
        info.bindingCount = static_cast<uint32_t>(bindings.size());
        info.pBindings = bindings.data();
        VkDescriptorSetLayout layout = VK_NULL_HANDLE;
        check(vkCreateDescriptorSetLayout(device_.get(), &info, nullptr, &layout), "vkCreateDescriptorSetLayout");
        device_.setName(layout, name);
        return DescriptorSetLayout(device_.get(), layout);
    }));
}

StoredPipelineLayout PipelineStore::pipelineLayout(std::span<const VkDescriptorSetLayout> sets,
                                                   std::span<const VkPushConstantRange> push, const std::string& name) {
    StoreKey key("pipeline layout");
    key.add(name);
    key.add(sets.size());
    for (const VkDescriptorSetLayout set : sets) key.add(set);
    key.add(push.size());
    for (const VkPushConstantRange& range : push) key.add(range.stageFlags).add(range.offset).add(range.size);
    return StoredPipelineLayout(heldOrMade(pipelineLayouts_, key.bytes(), [&] {
        VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
        info.setLayoutCount = static_cast<uint32_t>(sets.size());
        info.pSetLayouts = sets.data();
        info.pushConstantRangeCount = static_cast<uint32_t>(push.size());
        info.pPushConstantRanges = push.data();
        VkPipelineLayout layout = VK_NULL_HANDLE;
        check(vkCreatePipelineLayout(device_.get(), &info, nullptr, &layout), "vkCreatePipelineLayout");
        device_.setName(layout, name);
        return PipelineLayout(device_.get(), layout);
    }));
}

StoredPipeline PipelineStore::pipeline(const StoreKey& key, const std::string& name, const std::function<VkPipeline()>& build) {
    StoreKey named = key;
    named.add(name);
    return StoredPipeline(heldOrMade(pipelines_, named.bytes(), [&] {
        Pipeline made(device_.get(), build()); // build throws, with nothing made, when the driver refuses
        device_.setName(made.get(), name);
        ++pipelinesBuilt_;
        return made;
    }));
}

PipelineStoreCounts PipelineStore::counts() const {
    return {pipelinesBuilt_, static_cast<uint32_t>(pipelines_.size())};
}

} // namespace sw::vk
