#pragma once
// The lit pass's depth as a pass after it may sample it (soft particles): an image view in
// VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL, bound read-only as the pass's depth attachment
// and readable as a texture at the same time.
#include <vulkan/vulkan.h>

#include <cstdint>

namespace sw::render {

struct SceneDepth {
    VkImageView view = VK_NULL_HANDLE; // null: the pass cannot read depth (drawn inside the lit pass)
    VkExtent2D extent{};
    // Changes whenever the image is re-created (and differs between renderers); the old one
    // was destroyed only after every frame that used it finished, so a set naming it may
    // then be rewritten.
    uint64_t generation = 0;
};

} // namespace sw::render
