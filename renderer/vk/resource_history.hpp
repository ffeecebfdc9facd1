#pragma once
// The synchronisation state of one image or buffer: its layout, the last write, and what
// read it since. The frame graph derives each barrier from it and the next use, and keeps
// it with the resource (GpuImage, GpuBuffer), so it holds across frames.
#include <vulkan/vulkan.h>

namespace sw::vk {

struct ResourceHistory {
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkPipelineStageFlags2 writeStages = VK_PIPELINE_STAGE_2_NONE;   // of the last write (or layout change)
    VkAccessFlags2 writeAccess = VK_ACCESS_2_NONE;
    VkPipelineStageFlags2 readStages = VK_PIPELINE_STAGE_2_NONE;    // reads since: a write waits for them
    VkPipelineStageFlags2 visibleStages = VK_PIPELINE_STAGE_2_NONE; // the last write is visible to these
    VkAccessFlags2 visibleAccess = VK_ACCESS_2_NONE;
    bool operator==(const ResourceHistory&) const = default;
};

} // namespace sw::vk
