#pragma once
// The Vulkan instance, the Khronos validation layer (synchronization validation on)
// and a debug messenger that counts what it prints, so tests can fail on any message.
#include <vulkan/vulkan.h>

#include <atomic>
#include <string>
#include <vector>

namespace sw::vk {

struct InstanceOptions {
    bool validation = false;
    std::vector<const char*> extensions; // e.g. the surface extensions GLFW asks for
};

struct ValidationCounters {
    std::atomic<int> errors{0};
    std::atomic<int> warnings{0};
    int total() const { return errors + warnings; }
};

class Instance {
public:
    explicit Instance(const InstanceOptions& options);
    ~Instance();
    Instance(const Instance&) = delete;
    Instance& operator=(const Instance&) = delete;

    VkInstance get() const { return instance_; }
    bool validationEnabled() const { return validation_; }
    const ValidationCounters& messages() const { return counters_; }
    bool hasDebugUtils() const { return messenger_ != VK_NULL_HANDLE; }

private:
    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    bool validation_ = false;
    ValidationCounters counters_;
};

// True when $SW_VALIDATION is 1 (tests set it), or the build is a debug build.
bool validationRequestedByEnvironment();

} // namespace sw::vk
