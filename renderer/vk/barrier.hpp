#pragma once
// synchronization2 barriers, written out once so passes only say what they need.
#include "device.hpp"

namespace sw::vk {

struct ImageState {
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkPipelineStageFlags2 stage = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 access = VK_ACCESS_2_NONE;
};

// States that several passes share. A colour attachment drawn and blended over: its
// reads and writes come before the next pass's.
inline constexpr ImageState kColorAttachmentBlended{
    VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
    VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT};
// A depth attachment tested and written.
inline constexpr ImageState kDepthAttachmentTested{
    VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT};

void imageBarrier(const Device& device, VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect,
                  const ImageState& from, const ImageState& to, uint32_t baseMip = 0,
                  uint32_t mipCount = VK_REMAINING_MIP_LEVELS);

void memoryBarrier(const Device& device, VkCommandBuffer cmd, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess);

// Named scopes that show in validation messages and capture tools.
class DebugLabel {
public:
    DebugLabel(const Device& device, VkCommandBuffer cmd, const char* name);
    ~DebugLabel();
    DebugLabel(const DebugLabel&) = delete;
    DebugLabel& operator=(const DebugLabel&) = delete;

private:
    const Device& device_;
    VkCommandBuffer cmd_;
};

} // namespace sw::vk
