#include "graph_plan.hpp"

#include "graph_error.hpp"
#include "rendering_merge.hpp"

#include <algorithm>
#include <map>
#include <queue>
#include <set>

namespace sw::graph {
namespace {

constexpr VkAccessFlags2 kWriteAccess = VK_ACCESS_2_SHADER_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT |
                                        VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT |
                                        VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT |
                                        VK_ACCESS_2_HOST_WRITE_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT;

// The passes the frame needs: those with side effects, those that leave an export or the
// last version of a resource that outlives the frame, and every writer of what a needed
// pass reads.
std::vector<bool> neededPasses(const GraphDecl& decl) {
    std::vector<bool> needed(decl.passes.size(), false);
    std::vector<uint32_t> work;
    const auto need = [&](uint32_t pass) {
        if (!needed[pass]) {
            needed[pass] = true;
            work.push_back(pass);
        }
    };
    for (uint32_t p = 0; p < decl.passes.size(); ++p)
        if (decl.passes[p].sideEffects) need(p);
    for (const ResourceDecl& resource : decl.resources) {
        if (resource.exportUse && resource.exportVersion > 0) need(resource.writers[resource.exportVersion - 1]);
        if (resource.imported && resource.importedContents && resource.latest() > 0) need(resource.writers.back());
    }
    while (!work.empty()) {
        const uint32_t pass = work.back();
        work.pop_back();
        for (const AccessDecl& access : decl.passes[pass].accesses)
            if (dependsOnContents(decl.resources[access.resource], access))
                need(decl.resources[access.resource].writers[access.version - 1]);
    }
    return needed;
}

std::string cullReason(const GraphDecl& decl, const PassDecl& pass) {
    std::string outputs;
    for (const AccessDecl& access : pass.accesses) {
        if (!access.writes()) continue;
        if (!outputs.empty()) outputs += ", ";
        outputs += "'" + decl.resources[access.resource].name + "'";
    }
    return outputs.empty() ? "it writes nothing" : "nothing reads what it writes (" + outputs + ")";
}

using Edges = std::vector<std::set<uint32_t>>; // edges[a]: the passes that must run after a

// Writer before reader, reader before the next writer, writer before the next writer,
// among the passes that run: a culled writer in between orders nothing, so each access
// is tied to the nearest writer that runs on either side of it.
Edges orderEdges(const GraphDecl& decl, const std::vector<bool>& needed) {
    Edges after(decl.passes.size());
    for (uint32_t p = 0; p < decl.passes.size(); ++p) {
        if (!needed[p]) continue;
        for (const AccessDecl& access : decl.passes[p].accesses) {
            const std::vector<uint32_t>& writers = decl.resources[access.resource].writers; // writers[v - 1] left v
            for (uint32_t v = access.version; v > 0; --v) { // the last writer that runs, up to this version
                const uint32_t writer = writers[v - 1];
                if (writer == p || !needed[writer]) continue;
                after[writer].insert(p);
                break;
            }
            if (access.writes()) continue;
            for (uint32_t v = access.version + 1; v <= writers.size(); ++v) { // the next writer that runs
                const uint32_t writer = writers[v - 1];
                if (writer == p || !needed[writer]) continue;
                after[p].insert(writer);
                break;
            }
        }
    }
    return after;
}

[[noreturn]] void reportCycle(const GraphDecl& decl, const Edges& after, const std::vector<bool>& left) {
    // Walk forward among the passes left: the walk must come back to a pass it saw.
    uint32_t start = 0;
    while (!left[start]) ++start;
    std::vector<uint32_t> path{start};
    std::map<uint32_t, size_t> seen{{start, 0}};
    for (;;) {
        uint32_t next = kNoResource;
        for (uint32_t candidate : after[path.back()])
            if (left[candidate]) {
                next = candidate;
                break;
            }
        if (next == kNoResource) throw GraphError("the passes cannot be ordered"); // cannot happen: all left have an edge in
        if (auto it = seen.find(next); it != seen.end()) {
            std::string text;
            for (size_t i = it->second; i < path.size(); ++i) text += "'" + decl.passes[path[i]].name + "' -> ";
            throw GraphError("a cycle: " + text + "'" + decl.passes[next].name + "'");
        }
        seen[next] = path.size();
        path.push_back(next);
    }
}

std::vector<uint32_t> executionOrder(const GraphDecl& decl, const std::vector<bool>& needed) {
    const Edges after = orderEdges(decl, needed);
    std::vector<uint32_t> incoming(decl.passes.size(), 0);
    for (uint32_t p = 0; p < decl.passes.size(); ++p)
        for (uint32_t q : after[p]) ++incoming[q];
    // Among the passes that may run next, the one declared first.
    std::priority_queue<uint32_t, std::vector<uint32_t>, std::greater<>> ready;
    size_t count = 0;
    for (uint32_t p = 0; p < decl.passes.size(); ++p) {
        if (!needed[p]) continue;
        ++count;
        if (incoming[p] == 0) ready.push(p);
    }
    std::vector<uint32_t> order;
    while (!ready.empty()) {
        const uint32_t p = ready.top();
        ready.pop();
        order.push_back(p);
        for (uint32_t q : after[p])
            if (--incoming[q] == 0) ready.push(q);
    }
    if (order.size() != count) {
        std::vector<bool> left = needed;
        for (uint32_t p : order) left[p] = false;
        reportCycle(decl, after, left);
    }
    return order;
}

// One resource's uses in one pass, merged into the state the pass needs it in.
struct MergedUse {
    VkPipelineStageFlags2 stages = 0;
    VkAccessFlags2 access = 0;
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    bool writes = false;
    bool keeps = false; // some use needs what is there; else it may be discarded
    std::vector<Use> uses;
};

VkImageLayout mergedLayout(const std::string& pass, const ResourceDecl& resource, const std::vector<Use>& uses) {
    std::set<VkImageLayout> layouts;
    for (Use use : uses) layouts.insert(useInfo(use).layout);
    if (layouts.size() == 1) return *layouts.begin();
    const auto only = [&](std::initializer_list<Use> allowed) {
        return std::all_of(uses.begin(), uses.end(),
                           [&](Use u) { return std::find(allowed.begin(), allowed.end(), u) != allowed.end(); });
    };
    // A read-only depth attachment that the pass also samples (soft particles).
    if (only({Use::DepthReadOnly, Use::Sampled})) return VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL;
    if (only({Use::Sampled, Use::StorageRead, Use::StorageWrite, Use::StorageReadWrite})) return VK_IMAGE_LAYOUT_GENERAL;
    std::string names;
    for (Use use : uses) names += (names.empty() ? "" : " and as ") + std::string(useInfo(use).name);
    throw GraphError("pass '" + pass + "' uses '" + resource.name + "' as " + names + ", which cannot share a layout");
}

std::map<uint32_t, MergedUse> mergeUses(const GraphDecl& decl, const PassDecl& pass) {
    std::map<uint32_t, MergedUse> merged;
    for (const AccessDecl& access : pass.accesses) {
        const ResourceDecl& resource = decl.resources[access.resource];
        MergedUse& use = merged[access.resource];
        use.stages |= stagesOf(access.use, access.shaderStages);
        use.access |= useInfo(access.use).access;
        use.writes = use.writes || access.writes();
        use.keeps = use.keeps || (access.load == Load::Keep && hasContents(resource, access.version));
        use.uses.push_back(access.use);
    }
    for (auto& [index, use] : merged)
        if (decl.resources[index].image) use.layout = mergedLayout(pass.name, decl.resources[index], use.uses);
    return merged;
}

// The barrier (if any) that takes `state` to the use, and the state after it.
std::optional<PlannedBarrier> transition(uint32_t resource, bool image, ResourceHistory& state, const MergedUse& use) {
    PlannedBarrier barrier;
    barrier.resource = resource;
    barrier.dstStages = use.stages;
    barrier.dstAccess = use.access;
    const VkImageLayout oldLayout = use.keeps ? state.layout : VK_IMAGE_LAYOUT_UNDEFINED;
    const bool layoutChange = image && oldLayout != use.layout;
    std::optional<PlannedBarrier> result;
    if (layoutChange || use.writes) {
        barrier.srcStages = state.writeStages | state.readStages;
        barrier.srcAccess = state.writeAccess;
        if (image) {
            barrier.oldLayout = oldLayout;
            barrier.newLayout = use.layout;
        }
        if (layoutChange || barrier.srcStages != 0) result = barrier;
        state.layout = image ? use.layout : state.layout;
        state.writeStages = use.stages;
        state.writeAccess = use.writes ? (use.access & kWriteAccess) : VK_ACCESS_2_NONE;
        state.readStages = use.writes ? VK_PIPELINE_STAGE_2_NONE : use.stages;
        // A write is visible to no one yet, not even a later pass at the same stage; a
        // transition for a read is visible to that read.
        state.visibleStages = use.writes ? VK_PIPELINE_STAGE_2_NONE : use.stages;
        state.visibleAccess = use.writes ? VK_ACCESS_2_NONE : use.access;
        return result;
    }
    const bool unseen = (use.stages & ~state.visibleStages) != 0 || (use.access & ~state.visibleAccess) != 0;
    if (state.writeStages != 0 && unseen) {
        barrier.srcStages = state.writeStages;
        barrier.srcAccess = state.writeAccess;
        if (image) barrier.oldLayout = barrier.newLayout = state.layout;
        result = barrier;
        state.visibleStages |= use.stages;
        state.visibleAccess |= use.access;
    }
    state.readStages |= use.stages;
    return result;
}

PlannedAttachment plannedAttachment(const GraphDecl& decl, const std::vector<bool>& needed, const AccessDecl& access,
                                    VkImageLayout layout) {
    PlannedAttachment attachment;
    attachment.resource = access.resource;
    attachment.layout = layout;
    attachment.clear = access.clear;
    attachment.load = access.load == Load::Clear ? VK_ATTACHMENT_LOAD_OP_CLEAR
                      : access.load == Load::Discard ? VK_ATTACHMENT_LOAD_OP_DONT_CARE
                                                     : VK_ATTACHMENT_LOAD_OP_LOAD;
    if (!access.writes()) attachment.store = VK_ATTACHMENT_STORE_OP_NONE;
    else attachment.store = versionWanted(decl, needed, access.resource, access.version + 1) ? VK_ATTACHMENT_STORE_OP_STORE
                                                                                             : VK_ATTACHMENT_STORE_OP_DONT_CARE;
    return attachment;
}

PlannedPass planPass(const GraphDecl& decl, const std::vector<bool>& needed, uint32_t index,
                     std::vector<ResourceHistory>& states) {
    const PassDecl& pass = decl.passes[index];
    PlannedPass planned;
    planned.pass = index;
    std::map<uint32_t, MergedUse> merged = mergeUses(decl, pass);
    for (auto& [resource, use] : merged) {
        // Depth tested but not written stays in the layout it was drawn in: a pass that
        // follows the one that drew it can then continue the same rendering.
        const VkImageLayout found = states[resource].layout;
        const bool onlyTested = std::all_of(use.uses.begin(), use.uses.end(), [](Use u) { return u == Use::DepthReadOnly; });
        if (onlyTested && use.keeps &&
            (found == VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL || found == VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL))
            use.layout = found;
    }
    for (const auto& [resource, use] : merged) {
        const bool image = decl.resources[resource].image;
        if (auto barrier = transition(resource, image, states[resource], use)) planned.barriers.push_back(*barrier);
        if (image) planned.layouts.emplace_back(resource, use.layout);
    }
    for (const AccessDecl& access : pass.accesses) {
        const UseInfo& info = useInfo(access.use);
        if (!info.attachment) continue;
        const ResourceDecl& resource = decl.resources[access.resource];
        const PlannedAttachment attachment = plannedAttachment(decl, needed, access, merged.at(access.resource).layout);
        if (access.use == Use::ColorAttachment) planned.colors.push_back(attachment);
        else if (planned.depth) throw GraphError("pass '" + pass.name + "' has two depth attachments");
        else planned.depth = attachment;
        if (planned.area.width == 0) planned.area = resource.extent;
        else if (planned.area.width != resource.extent.width || planned.area.height != resource.extent.height)
            throw GraphError("pass '" + pass.name + "': '" + resource.name + "' is not the size of its other attachments");
    }
    if (pass.kind == PassKind::Graphics && planned.area.width == 0)
        throw GraphError("graphics pass '" + pass.name + "' has no attachment to render into");
    return planned;
}

} // namespace

bool versionWanted(const GraphDecl& decl, const std::vector<bool>& readers, uint32_t resourceIndex, uint32_t version) {
    const ResourceDecl& resource = decl.resources[resourceIndex];
    if (resource.exportUse && resource.exportVersion == version) return true;
    if (resource.imported && resource.importedContents && version == resource.latest()) return true;
    for (uint32_t p = 0; p < decl.passes.size(); ++p) {
        if (!readers[p]) continue;
        for (const AccessDecl& access : decl.passes[p].accesses)
            if (access.resource == resourceIndex && access.version == version && dependsOnContents(resource, access))
                return true;
    }
    return false;
}

FramePlan planFrame(const GraphDecl& decl) {
    FramePlan plan;
    const std::vector<bool> needed = neededPasses(decl);
    for (uint32_t p = 0; p < decl.passes.size(); ++p)
        if (!needed[p]) plan.culled.push_back({p, cullReason(decl, decl.passes[p])});
    std::vector<ResourceHistory> states;
    for (const ResourceDecl& resource : decl.resources) states.push_back(resource.initial);
    RenderingMerger merger(decl, needed, plan);
    for (uint32_t pass : executionOrder(decl, needed)) {
        const std::vector<ResourceHistory> before = states;
        plan.passes.push_back(planPass(decl, needed, pass, states));
        merger.add(states, before);
    }
    merger.finish();
    for (uint32_t r = 0; r < decl.resources.size(); ++r) {
        const ResourceDecl& resource = decl.resources[r];
        if (!resource.exportUse) continue;
        const UseInfo& info = useInfo(*resource.exportUse);
        MergedUse use;
        use.stages = info.stages;
        use.access = info.access;
        use.layout = info.layout;
        use.uses = {*resource.exportUse};
        use.keeps = true;
        if (auto barrier = transition(r, resource.image, states[r], use)) plan.exits.push_back(*barrier);
    }
    plan.finalHistory = std::move(states);
    plan.imageUsage.assign(decl.resources.size(), 0);
    plan.bufferUsage.assign(decl.resources.size(), 0);
    for (const PassDecl& pass : decl.passes)
        for (const AccessDecl& access : pass.accesses) {
            plan.imageUsage[access.resource] |= useInfo(access.use).imageUsage;
            plan.bufferUsage[access.resource] |= useInfo(access.use).bufferUsage;
        }
    for (uint32_t r = 0; r < decl.resources.size(); ++r)
        if (decl.resources[r].exportUse) {
            plan.imageUsage[r] |= useInfo(*decl.resources[r].exportUse).imageUsage;
            plan.bufferUsage[r] |= useInfo(*decl.resources[r].exportUse).bufferUsage;
        }
    return plan;
}

} // namespace sw::graph
