#pragma once
// What the graph derives from a declared frame, before anything is recorded: which passes
// run and in what order (a pass whose outputs nothing reads is culled), every barrier and
// layout transition, each attachment's load and store ops, and the state each resource is
// left in. Pure: no device, so tests check it exactly.
#include "graph_decl.hpp"

#include <optional>
#include <string>
#include <vector>

namespace sw::graph {

struct PlannedBarrier {
    uint32_t resource = kNoResource;
    VkPipelineStageFlags2 srcStages = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 srcAccess = VK_ACCESS_2_NONE;
    VkPipelineStageFlags2 dstStages = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 dstAccess = VK_ACCESS_2_NONE;
    VkImageLayout oldLayout = VK_IMAGE_LAYOUT_UNDEFINED; // images only
    VkImageLayout newLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    bool operator==(const PlannedBarrier&) const = default;
};

struct PlannedAttachment {
    uint32_t resource = kNoResource;
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkAttachmentLoadOp load = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    VkAttachmentStoreOp store = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    VkClearValue clear{};
};

struct PlannedPass {
    uint32_t pass = 0; // index into GraphDecl::passes
    std::vector<PlannedBarrier> barriers; // before the pass, in one vkCmdPipelineBarrier2
    std::vector<PlannedAttachment> colors;
    std::optional<PlannedAttachment> depth;
    VkExtent2D area{0, 0}; // graphics passes: the attachments' size
    std::vector<std::pair<uint32_t, VkImageLayout>> layouts; // every image the pass uses, as it finds it
    // Drawn inside the rendering an earlier pass began (rendering_merge.hpp): no barriers
    // of its own, and its attachments' load and store ops unused: the rendering's are
    // those of the pass that began it.
    bool continuesRendering = false;
};

struct CulledPass {
    uint32_t pass = 0;
    std::string reason;
};

struct FramePlan {
    std::vector<PlannedPass> passes; // in execution order
    std::vector<CulledPass> culled;
    std::vector<PlannedBarrier> exits; // after the last pass: exports to their final uses
    std::vector<ResourceHistory> finalHistory; // per resource, as the frame leaves it
    std::vector<VkImageUsageFlags> imageUsage;  // per resource: what its uses need
    std::vector<VkBufferUsageFlags> bufferUsage;
};

// Consecutive graphics passes over the same attachments share one rendering
// (rendering_merge.hpp). Throws GraphError for a cycle, a pass whose attachments differ
// in size, or a resource used in two ways that one pass cannot have at once.
FramePlan planFrame(const GraphDecl& decl);

} // namespace sw::graph
