#include "sampler.hpp"

#include "check.hpp"

namespace sw::vk {

Sampler createSampler(const Device& device, const VkSamplerCreateInfo& info, const char* name) {
    VkSampler sampler = VK_NULL_HANDLE;
    check(vkCreateSampler(device.get(), &info, nullptr, &sampler), "vkCreateSampler");
    device.setName(sampler, name);
    return Sampler(device.get(), sampler);
}

Sampler createClampedSampler(const Device& device, VkFilter filter, const char* name) {
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.magFilter = info.minFilter = filter;
    info.addressModeU = info.addressModeV = info.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    return createSampler(device, info, name);
}

} // namespace sw::vk
