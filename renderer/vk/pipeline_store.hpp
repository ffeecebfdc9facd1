#pragma once
// Every pipeline, pipeline layout and descriptor set layout, made once for what defines it
// and kept for the life of the context. A tier switch, a post-effect switch or a new level
// session rebuilds its passes; what they ask for again is found here, so the driver does
// not compile it again (seconds on lavapipe, and heap it keeps: docs/reliability.md) and
// switching back to a configuration seen before costs no compile at all.
//
// Keys are made of content, never of a handle another owner may destroy: a shader by a
// hash of its SPIR-V (ShaderCode), a layout by the layouts the store itself made.
#include "device.hpp"

#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <unordered_map>
#include <vector>

namespace sw::vk {

using StoredPipeline = Borrowed<VkPipeline>;
using StoredPipelineLayout = Borrowed<VkPipelineLayout>;
using StoredSetLayout = Borrowed<VkDescriptorSetLayout>;

// A shader module and what identifies its code, for a pipeline key.
struct ShaderCode {
    VkShaderModule module = VK_NULL_HANDLE;
    uint64_t hash = 0; // spirvHash() of the module's words
    explicit operator bool() const { return module != VK_NULL_HANDLE; }
};

uint64_t spirvHash(std::span<const uint32_t> words);

// The bytes of a key, field by field (never a struct's padding).
class StoreKey {
public:
    explicit StoreKey(std::string_view kind) : bytes_(kind) {}
    template <typename T>
        requires(std::is_arithmetic_v<T> || std::is_enum_v<T> || std::is_pointer_v<T>)
    StoreKey& add(const T& value) {
        bytes_.append(reinterpret_cast<const char*>(&value), sizeof value);
        return *this;
    }
    StoreKey& add(std::string_view text);
    StoreKey& add(const ShaderCode& code); // the hash only: the module's handle may be reused
    StoreKey& add(VkShaderModule) = delete; // its code is what identifies it (ShaderCode)
    const std::string& bytes() const { return bytes_; }

private:
    std::string bytes_;
};

struct PipelineStoreCounts {
    uint32_t pipelinesBuilt = 0; // by the driver, since the store was made
    uint32_t pipelinesHeld = 0;
};

class PipelineStore {
public:
    explicit PipelineStore(const Device& device) : device_(device) {}
    PipelineStore(const PipelineStore&) = delete;
    PipelineStore& operator=(const PipelineStore&) = delete;

    // No immutable samplers: a sampler's handle would be part of the key.
    StoredSetLayout setLayout(std::span<const VkDescriptorSetLayoutBinding> bindings, const std::string& name);
    // `sets` come from setLayout(), so their handles identify their content.
    StoredPipelineLayout pipelineLayout(std::span<const VkDescriptorSetLayout> sets,
                                        std::span<const VkPushConstantRange> push, const std::string& name);
    // The pipeline held for `key`, else what `build` makes (named `name`), held from then on.
    StoredPipeline pipeline(const StoreKey& key, const std::string& name, const std::function<VkPipeline()>& build);

    PipelineStoreCounts counts() const;

private:
    const Device& device_;
    std::unordered_map<std::string, DescriptorSetLayout> setLayouts_;
    std::unordered_map<std::string, PipelineLayout> pipelineLayouts_;
    std::unordered_map<std::string, Pipeline> pipelines_;
    uint32_t pipelinesBuilt_ = 0;
};

} // namespace sw::vk
