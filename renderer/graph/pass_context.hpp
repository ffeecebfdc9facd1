#pragma once
// What a pass's recording sees: its command buffer, the frame in flight, the area a
// graphics pass renders (the graph has begun rendering into its attachments, with the
// viewport and scissor over all of it), and the physical images and buffers behind the
// references it declared.
#include "graph_decl.hpp"

namespace sw::graph {

struct PlannedPass;

class PassContext {
public:
    PassContext(VkCommandBuffer cmd, uint32_t frameSlot, const GraphDecl& decl, const PlannedPass& pass);

    VkCommandBuffer cmd() const { return cmd_; }
    uint32_t frameSlot() const { return frameSlot_; }
    VkExtent2D area() const { return area_; }
    VkRect2D fullArea() const { return {{0, 0}, area_}; }

    VkImage image(ImageRef ref) const { return resource(ref.resource).vkImage; }
    VkImageView view(ImageRef ref) const { return resource(ref.resource).view; }
    // Its UNORM view (ImageInfo::rawView; its only view when its format is not sRGB);
    // GraphError for an sRGB image made without one.
    VkImageView rawView(ImageRef ref) const;
    VkExtent2D extent(ImageRef ref) const { return resource(ref.resource).extent; }
    VkFormat format(ImageRef ref) const { return resource(ref.resource).format; }
    // The layout the image is in for this pass (what a descriptor must say).
    VkImageLayout layout(ImageRef ref) const;
    VkBuffer buffer(BufferRef ref) const { return resource(ref.resource).vkBuffer; }

private:
    const ResourceDecl& resource(uint32_t index) const;
    VkCommandBuffer cmd_;
    uint32_t frameSlot_;
    const GraphDecl& decl_;
    const PlannedPass& pass_;
    VkExtent2D area_;
};

} // namespace sw::graph
