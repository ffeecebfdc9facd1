#pragma once
// Every VkResult goes through check(): a failure becomes an exception that names the call.
#include <vulkan/vulkan.h>

#include <stdexcept>
#include <string>

namespace sw::vk {

class VulkanError : public std::runtime_error {
public:
    VulkanError(const std::string& what, VkResult result);
    VkResult result() const { return result_; }

private:
    VkResult result_;
};

const char* resultName(VkResult result);

inline void check(VkResult result, const char* what) {
    if (result != VK_SUCCESS) throw VulkanError(what, result);
}

} // namespace sw::vk
