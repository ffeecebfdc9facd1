#include "rendering_merge.hpp"

namespace sw::graph {
namespace {

constexpr VkPipelineStageFlags2 kAttachmentStages = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT |
                                                    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT |
                                                    VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;

bool sameAttachment(const PlannedAttachment& a, const PlannedAttachment& b) {
    return a.resource == b.resource && a.layout == b.layout;
}

bool sameAttachments(const PlannedPass& a, const PlannedPass& b) {
    if (a.area.width != b.area.width || a.area.height != b.area.height) return false;
    if (a.colors.size() != b.colors.size() || a.depth.has_value() != b.depth.has_value()) return false;
    for (size_t i = 0; i < a.colors.size(); ++i)
        if (!sameAttachment(a.colors[i], b.colors[i])) return false;
    return !a.depth || sameAttachment(*a.depth, *b.depth);
}

bool isAttachmentOf(const PlannedPass& pass, uint32_t resource) {
    for (const PlannedAttachment& color : pass.colors)
        if (color.resource == resource) return true;
    return pass.depth && pass.depth->resource == resource;
}

// A pass that clears or discards needs a rendering of its own.
bool keepsEveryAttachment(const PlannedPass& pass) {
    for (const PlannedAttachment& color : pass.colors)
        if (color.load != VK_ATTACHMENT_LOAD_OP_LOAD) return false;
    return !pass.depth || pass.depth->load == VK_ATTACHMENT_LOAD_OP_LOAD;
}

bool writes(const PassDecl& pass, uint32_t resource) {
    for (const AccessDecl& access : pass.accesses)
        if (access.resource == resource && access.writes()) return true;
    return false;
}

} // namespace

RenderingMerger::RenderingMerger(const GraphDecl& decl, const std::vector<bool>& needed, FramePlan& plan)
    : decl_(decl), needed_(needed), plan_(plan) {}

// `moved`: the barriers to move before the group's first pass. A barrier inside a
// rendering would have to wait on the rendering itself.
bool RenderingMerger::canJoin(const PlannedPass& next, std::vector<PlannedBarrier>& moved) const {
    const PlannedPass& head = plan_.passes[group_.first];
    if (decl_.passes[next.pass].kind != PassKind::Graphics || !sameAttachments(head, next) || !keepsEveryAttachment(next))
        return false;
    for (const AccessDecl& access : decl_.passes[next.pass].accesses)
        if (isAttachmentOf(head, access.resource) && !useInfo(access.use).attachment) return false;
    for (const PlannedBarrier& barrier : next.barriers) {
        if (isAttachmentOf(head, barrier.resource)) {
            // Rasterization order covers it only where everything it waits for is in the
            // group: the attachment's last write is a member's, and so are the reads since.
            const bool ordered = barrier.oldLayout == barrier.newLayout && group_.written.count(barrier.resource) &&
                                 (barrier.srcStages & ~kAttachmentStages) == 0 &&
                                 (barrier.dstStages & ~kAttachmentStages) == 0;
            if (!ordered) return false;
        } else if (group_.touched.count(barrier.resource)) {
            return false;
        } else {
            moved.push_back(barrier);
        }
    }
    return true;
}

void RenderingMerger::join(uint32_t pass) {
    group_.members[pass] = true;
    ++group_.size;
    for (const AccessDecl& access : decl_.passes[pass].accesses) {
        group_.touched.insert(access.resource);
        if (access.writes() && useInfo(access.use).attachment) group_.written.insert(access.resource);
    }
}

void RenderingMerger::add(std::vector<ResourceHistory>& states, const std::vector<ResourceHistory>& before) {
    PlannedPass& pass = plan_.passes.back();
    std::vector<PlannedBarrier> moved;
    if (open_ && canJoin(pass, moved)) {
        PlannedPass& head = plan_.passes[group_.first];
        for (const PlannedBarrier& barrier : pass.barriers) {
            if (!isAttachmentOf(head, barrier.resource) || writes(decl_.passes[pass.pass], barrier.resource)) continue;
            states[barrier.resource].visibleStages = before[barrier.resource].visibleStages;
            states[barrier.resource].visibleAccess = before[barrier.resource].visibleAccess;
        }
        head.barriers.insert(head.barriers.end(), moved.begin(), moved.end());
        pass.barriers.clear();
        pass.continuesRendering = true;
        join(pass.pass);
        return;
    }
    if (open_) close();
    open_ = decl_.passes[pass.pass].kind == PassKind::Graphics;
    if (!open_) return;
    group_ = Group{plan_.passes.size() - 1, 0, std::vector<bool>(decl_.passes.size(), false), {}, {}};
    join(pass.pass);
}

void RenderingMerger::finish() {
    if (open_) close();
    open_ = false;
}

// The group's end stores the version it leaves where a pass after the group (or the
// frame) needs it; does nothing at all to an attachment no member wrote.
void RenderingMerger::close() {
    if (group_.size < 2) return;
    std::vector<bool> after = needed_;
    for (uint32_t p = 0; p < decl_.passes.size(); ++p)
        if (group_.members[p]) after[p] = false;
    const auto store = [&](uint32_t resource) {
        uint32_t leaves = 0;
        for (uint32_t p = 0; p < decl_.passes.size(); ++p) {
            if (!group_.members[p]) continue;
            for (const AccessDecl& access : decl_.passes[p].accesses)
                if (access.resource == resource && access.writes()) leaves = std::max(leaves, access.version + 1);
        }
        if (leaves == 0) return VK_ATTACHMENT_STORE_OP_NONE;
        return versionWanted(decl_, after, resource, leaves) ? VK_ATTACHMENT_STORE_OP_STORE : VK_ATTACHMENT_STORE_OP_DONT_CARE;
    };
    PlannedPass& head = plan_.passes[group_.first];
    for (PlannedAttachment& color : head.colors) color.store = store(color.resource);
    if (head.depth) head.depth->store = store(head.depth->resource);
}

} // namespace sw::graph
