#include "pass_context.hpp"

#include "graph_error.hpp"
#include "graph_plan.hpp"
#include "resources.hpp"

namespace sw::graph {

PassContext::PassContext(VkCommandBuffer cmd, uint32_t frameSlot, const GraphDecl& decl, const PlannedPass& pass)
    : cmd_(cmd), frameSlot_(frameSlot), decl_(decl), pass_(pass), area_(pass.area) {}

const ResourceDecl& PassContext::resource(uint32_t index) const {
    if (index >= decl_.resources.size()) throw GraphError("a pass asked for a resource this graph does not have");
    return decl_.resources[index];
}

VkImageView PassContext::rawView(ImageRef ref) const {
    const ResourceDecl& image = resource(ref.resource);
    if (image.rawView == VK_NULL_HANDLE && vk::rawFormatOf(image.format) == image.format) return image.view; // its bytes as they are
    if (image.rawView == VK_NULL_HANDLE) throw GraphError("'" + image.name + "' was made without a raw view (ImageInfo::rawView)");
    return image.rawView;
}

VkImageLayout PassContext::layout(ImageRef ref) const {
    for (const auto& [resource, layout] : pass_.layouts)
        if (resource == ref.resource) return layout;
    throw GraphError("pass '" + decl_.passes[pass_.pass].name + "' did not declare '" + resource(ref.resource).name + "'");
}

} // namespace sw::graph
