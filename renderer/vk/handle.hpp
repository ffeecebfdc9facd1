#pragma once
// A movable, non-copyable owner for each device-level Vulkan handle. The destroy
// function is part of the type, so a Buffer can never be freed as an Image.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <utility>

namespace sw::vk {

template <typename T> struct ObjectTypeOf;
#define SW_OBJECT_TYPE(T, E) template <> struct ObjectTypeOf<T> { static constexpr VkObjectType value = E; };
SW_OBJECT_TYPE(VkBuffer, VK_OBJECT_TYPE_BUFFER)
SW_OBJECT_TYPE(VkImage, VK_OBJECT_TYPE_IMAGE)
SW_OBJECT_TYPE(VkImageView, VK_OBJECT_TYPE_IMAGE_VIEW)
SW_OBJECT_TYPE(VkSampler, VK_OBJECT_TYPE_SAMPLER)
SW_OBJECT_TYPE(VkFence, VK_OBJECT_TYPE_FENCE)
SW_OBJECT_TYPE(VkSemaphore, VK_OBJECT_TYPE_SEMAPHORE)
SW_OBJECT_TYPE(VkCommandPool, VK_OBJECT_TYPE_COMMAND_POOL)
SW_OBJECT_TYPE(VkCommandBuffer, VK_OBJECT_TYPE_COMMAND_BUFFER)
SW_OBJECT_TYPE(VkQueryPool, VK_OBJECT_TYPE_QUERY_POOL)
SW_OBJECT_TYPE(VkShaderModule, VK_OBJECT_TYPE_SHADER_MODULE)
SW_OBJECT_TYPE(VkPipeline, VK_OBJECT_TYPE_PIPELINE)
SW_OBJECT_TYPE(VkPipelineLayout, VK_OBJECT_TYPE_PIPELINE_LAYOUT)
SW_OBJECT_TYPE(VkDescriptorSetLayout, VK_OBJECT_TYPE_DESCRIPTOR_SET_LAYOUT)
SW_OBJECT_TYPE(VkDescriptorPool, VK_OBJECT_TYPE_DESCRIPTOR_POOL)
SW_OBJECT_TYPE(VkDescriptorSet, VK_OBJECT_TYPE_DESCRIPTOR_SET)
SW_OBJECT_TYPE(VkDeviceMemory, VK_OBJECT_TYPE_DEVICE_MEMORY)
SW_OBJECT_TYPE(VkQueue, VK_OBJECT_TYPE_QUEUE)
SW_OBJECT_TYPE(VkPipelineCache, VK_OBJECT_TYPE_PIPELINE_CACHE)
#undef SW_OBJECT_TYPE

namespace detail {
// Tells the validation layer to forget a handle's debug name before it is destroyed. The
// layer keeps names by handle value until it is told, so without this every image, view
// and pipeline a long session made and destroyed would stay in its table
// (docs/reliability.md, "The soak"). Nothing happens where no device names its objects.
void forgetObjectName(VkDevice device, VkObjectType type, uint64_t handle);
} // namespace detail

template <typename T, void (*Destroy)(VkDevice, T, const VkAllocationCallbacks*)>
class Owned {
public:
    Owned() = default;
    Owned(VkDevice device, T handle) : device_(device), handle_(handle) {}
    Owned(const Owned&) = delete;
    Owned& operator=(const Owned&) = delete;
    Owned(Owned&& other) noexcept
        : device_(std::exchange(other.device_, VK_NULL_HANDLE)), handle_(std::exchange(other.handle_, VK_NULL_HANDLE)) {}
    Owned& operator=(Owned&& other) noexcept {
        if (this != &other) {
            reset();
            device_ = std::exchange(other.device_, VK_NULL_HANDLE);
            handle_ = std::exchange(other.handle_, VK_NULL_HANDLE);
        }
        return *this;
    }
    ~Owned() { reset(); }

    void reset() {
        if (handle_ != VK_NULL_HANDLE) {
            detail::forgetObjectName(device_, ObjectTypeOf<T>::value, reinterpret_cast<uint64_t>(handle_));
            Destroy(device_, handle_, nullptr);
        }
        handle_ = VK_NULL_HANDLE;
    }
    T get() const { return handle_; }
    explicit operator bool() const { return handle_ != VK_NULL_HANDLE; }

private:
    VkDevice device_ = VK_NULL_HANDLE;
    T handle_ = VK_NULL_HANDLE;
};

using Buffer = Owned<VkBuffer, vkDestroyBuffer>;
using Image = Owned<VkImage, vkDestroyImage>;
using ImageView = Owned<VkImageView, vkDestroyImageView>;
using Sampler = Owned<VkSampler, vkDestroySampler>;
using Fence = Owned<VkFence, vkDestroyFence>;
using Semaphore = Owned<VkSemaphore, vkDestroySemaphore>;
using CommandPool = Owned<VkCommandPool, vkDestroyCommandPool>;
using QueryPool = Owned<VkQueryPool, vkDestroyQueryPool>;
using ShaderModule = Owned<VkShaderModule, vkDestroyShaderModule>;
using Pipeline = Owned<VkPipeline, vkDestroyPipeline>;
using PipelineLayout = Owned<VkPipelineLayout, vkDestroyPipelineLayout>;
using PipelineCacheHandle = Owned<VkPipelineCache, vkDestroyPipelineCache>;
using DescriptorSetLayout = Owned<VkDescriptorSetLayout, vkDestroyDescriptorSetLayout>;
using DescriptorPool = Owned<VkDescriptorPool, vkDestroyDescriptorPool>;
using DeviceMemory = Owned<VkDeviceMemory, vkFreeMemory>;

// A handle another owner keeps for longer than its user needs it (the context's pipeline
// store): get() as an owner has, and nothing destroyed when it goes.
template <typename T> class Borrowed {
public:
    Borrowed() = default;
    explicit Borrowed(T handle) : handle_(handle) {}
    T get() const { return handle_; }
    explicit operator bool() const { return handle_ != VK_NULL_HANDLE; }

private:
    T handle_ = VK_NULL_HANDLE;
};

} // namespace sw::vk
