#include "frame_graph.hpp"

#include <sstream>

namespace sw::graph {
namespace {

const char* kindName(PassKind kind) {
    switch (kind) {
    case PassKind::Graphics: return "graphics";
    case PassKind::Compute: return "compute";
    case PassKind::Transfer: return "transfer";
    }
    return "?";
}

const char* loadName(VkAttachmentLoadOp op) {
    switch (op) {
    case VK_ATTACHMENT_LOAD_OP_LOAD: return "load";
    case VK_ATTACHMENT_LOAD_OP_CLEAR: return "clear";
    default: return "don't care";
    }
}

const char* storeName(VkAttachmentStoreOp op) {
    switch (op) {
    case VK_ATTACHMENT_STORE_OP_STORE: return "store";
    case VK_ATTACHMENT_STORE_OP_NONE: return "none";
    default: return "don't care";
    }
}

void describeBarrier(std::ostream& out, const GraphDecl& decl, const PlannedBarrier& barrier) {
    const ResourceDecl& resource = decl.resources[barrier.resource];
    out << "       barrier " << resource.name << ": ";
    if (resource.image && barrier.oldLayout != barrier.newLayout)
        out << layoutName(barrier.oldLayout) << " -> " << layoutName(barrier.newLayout) << "; ";
    out << stageNames(barrier.srcStages) << " (" << accessNames(barrier.srcAccess) << ") -> "
        << stageNames(barrier.dstStages) << " (" << accessNames(barrier.dstAccess) << ")\n";
}

const PlannedAttachment* attachmentOf(const PlannedPass& pass, uint32_t resource) {
    for (const PlannedAttachment& color : pass.colors)
        if (color.resource == resource) return &color;
    if (pass.depth && pass.depth->resource == resource) return &*pass.depth;
    return nullptr;
}

} // namespace

std::string describeFrame(const GraphDecl& decl, const FramePlan& plan) {
    std::ostringstream out;
    out << "frame graph: " << plan.passes.size() << " passes, " << plan.culled.size() << " culled\n";
    int number = 0;
    const std::string* rendering = nullptr; // the pass that began the rendering now open
    for (const PlannedPass& planned : plan.passes) {
        const PassDecl& pass = decl.passes[planned.pass];
        out << "  " << ++number << ". " << pass.name << " (" << kindName(pass.kind) << ")\n";
        if (planned.continuesRendering && rendering) out << "       continues the rendering '" << *rendering << "' began\n";
        else rendering = &pass.name;
        for (const PlannedBarrier& barrier : planned.barriers) describeBarrier(out, decl, barrier);
        for (const AccessDecl& access : pass.accesses) {
            const ResourceDecl& resource = decl.resources[access.resource];
            out << (access.writes() ? "       writes  " : "       reads   ") << resource.name << ": "
                << useInfo(access.use).name;
            const PlannedAttachment* attachment = attachmentOf(planned, access.resource);
            // (A shared rendering's ops are those of the pass that began it.)
            if (attachment && useInfo(access.use).attachment && !planned.continuesRendering)
                out << ", " << loadName(attachment->load) << ", " << storeName(attachment->store);
            out << "\n";
        }
    }
    if (!plan.exits.empty()) {
        out << "  after the last pass\n";
        for (const PlannedBarrier& barrier : plan.exits) describeBarrier(out, decl, barrier);
    }
    if (!plan.culled.empty()) out << "culled:\n";
    for (const CulledPass& culled : plan.culled) out << "  " << decl.passes[culled.pass].name << ": " << culled.reason << "\n";
    return out.str();
}

std::string FrameGraph::describe() const { return describeFrame(builder_.decl(), plan_); }

} // namespace sw::graph
