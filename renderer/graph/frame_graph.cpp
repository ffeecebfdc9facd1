#include "frame_graph.hpp"

#include "barrier.hpp"
#include "graph_error.hpp"

#include <optional>
#include <vector>

namespace sw::graph {

FrameGraph::FrameGraph(vk::Context& context, uint32_t framesInFlight)
    : context_(context), pool_(context, framesInFlight) {}

GraphBuilder& FrameGraph::begin(VkExtent2D output) {
    builder_ = GraphBuilder(output);
    plan_ = {};
    return builder_;
}

void FrameGraph::execute(VkCommandBuffer cmd, uint32_t frameSlot, vk::GpuTimer* timer) {
    pool_.beginFrame();
    GraphDecl& decl = builder_.decl();
    // Transients: the frame finds each in the state the last frame left it in.
    histories_.assign(decl.resources.size(), nullptr);
    std::vector<bool> used(decl.resources.size(), false);
    FramePlan probe = planFrame(decl); // which resources the passes that run touch, and how
    for (const PlannedPass& pass : probe.passes)
        for (const AccessDecl& access : decl.passes[pass.pass].accesses) used[access.resource] = true;
    for (uint32_t r = 0; r < decl.resources.size(); ++r) {
        ResourceDecl& resource = decl.resources[r];
        if (resource.imported) {
            histories_[r] = resource.keptHistory;
            continue;
        }
        if (!used[r]) continue;
        if (resource.image) {
            vk::GpuImage& image =
                pool_.image(resource.name, resource.format, resource.extent, probe.imageUsage[r], resource.info.rawView);
            resource.vkImage = image.get();
            resource.view = image.view();
            resource.rawView = image.rawView();
            resource.initial = image.history();
            histories_[r] = &image.history();
        } else {
            vk::GpuBuffer& buffer = pool_.buffer(resource.name, resource.size, probe.bufferUsage[r]);
            resource.vkBuffer = buffer.get();
            resource.initial = buffer.history();
            histories_[r] = &buffer.history();
        }
    }
    plan_ = planFrame(decl); // again, from the states the transients are really in
    record(cmd, frameSlot, timer);
    for (uint32_t r = 0; r < decl.resources.size(); ++r)
        if (histories_[r]) *histories_[r] = plan_.finalHistory[r];
}

namespace {

template <typename VkBarrier> VkBarrier syncOf(VkStructureType type, const PlannedBarrier& planned) {
    VkBarrier barrier{type};
    barrier.srcStageMask = planned.srcStages;
    barrier.srcAccessMask = planned.srcAccess;
    barrier.dstStageMask = planned.dstStages;
    barrier.dstAccessMask = planned.dstAccess;
    barrier.srcQueueFamilyIndex = barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    return barrier;
}

void recordBarriers(const vk::Device& device, VkCommandBuffer cmd, const GraphDecl& decl,
                    const std::vector<PlannedBarrier>& barriers) {
    if (barriers.empty()) return;
    std::vector<VkImageMemoryBarrier2> images;
    std::vector<VkBufferMemoryBarrier2> buffers;
    for (const PlannedBarrier& planned : barriers) {
        const ResourceDecl& resource = decl.resources[planned.resource];
        if (resource.image) {
            auto barrier = syncOf<VkImageMemoryBarrier2>(VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2, planned);
            barrier.oldLayout = planned.oldLayout;
            barrier.newLayout = planned.newLayout;
            barrier.image = resource.vkImage;
            barrier.subresourceRange = {resource.aspect, 0, VK_REMAINING_MIP_LEVELS, 0, VK_REMAINING_ARRAY_LAYERS};
            images.push_back(barrier);
        } else {
            auto barrier = syncOf<VkBufferMemoryBarrier2>(VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2, planned);
            barrier.buffer = resource.vkBuffer;
            barrier.size = VK_WHOLE_SIZE;
            buffers.push_back(barrier);
        }
    }
    VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dependency.imageMemoryBarrierCount = static_cast<uint32_t>(images.size());
    dependency.pImageMemoryBarriers = images.data();
    dependency.bufferMemoryBarrierCount = static_cast<uint32_t>(buffers.size());
    dependency.pBufferMemoryBarriers = buffers.data();
    device.fn().cmdPipelineBarrier2(cmd, &dependency);
}

void setFullViewport(VkCommandBuffer cmd, VkExtent2D area) {
    const VkViewport viewport{0, 0, static_cast<float>(area.width), static_cast<float>(area.height), 0, 1};
    const VkRect2D scissor{{0, 0}, area};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
}

VkRenderingAttachmentInfo renderingAttachment(const GraphDecl& decl, const PlannedAttachment& planned) {
    VkRenderingAttachmentInfo attachment{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    attachment.imageView = decl.resources[planned.resource].view;
    attachment.imageLayout = planned.layout;
    attachment.loadOp = planned.load;
    attachment.storeOp = planned.store;
    attachment.clearValue = planned.clear;
    return attachment;
}

void beginRendering(const vk::Device& device, VkCommandBuffer cmd, const GraphDecl& decl, const PlannedPass& pass) {
    std::vector<VkRenderingAttachmentInfo> colors;
    for (const PlannedAttachment& color : pass.colors) colors.push_back(renderingAttachment(decl, color));
    VkRenderingAttachmentInfo depth{};
    if (pass.depth) depth = renderingAttachment(decl, *pass.depth);
    VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
    rendering.renderArea = {{0, 0}, pass.area};
    rendering.layerCount = 1;
    rendering.colorAttachmentCount = static_cast<uint32_t>(colors.size());
    rendering.pColorAttachments = colors.data();
    rendering.pDepthAttachment = pass.depth ? &depth : nullptr;
    device.fn().cmdBeginRendering(cmd, &rendering);
    setFullViewport(cmd, pass.area);
}

} // namespace

void FrameGraph::record(VkCommandBuffer cmd, uint32_t frameSlot, vk::GpuTimer* timer) {
    const vk::Device& device = context_.device();
    const GraphDecl& decl = builder_.decl();
    // Query resets cannot go inside a rendering, where a merged pass begins its timing.
    if (timer) timer->reserve(cmd, plan_.passes.size());
    for (size_t i = 0; i < plan_.passes.size(); ++i) {
        const PlannedPass& planned = plan_.passes[i];
        const PassDecl& pass = decl.passes[planned.pass];
        const bool graphics = pass.kind == PassKind::Graphics;
        const bool continued = i + 1 < plan_.passes.size() && plan_.passes[i + 1].continuesRendering;
        const bool shared = planned.continuesRendering || continued;
        // A pass's time covers its barriers and its rendering's begin and end, where it
        // has them; its fragment count and debug label sit inside a shared rendering.
        if (timer) timer->beginTime(cmd, pass.name);
        {
            std::optional<vk::DebugLabel> label;
            if (!shared) label.emplace(device, cmd, pass.name.c_str());
            if (planned.continuesRendering) {
                if (!planned.barriers.empty()) throw GraphError("pass '" + pass.name + "' has barriers inside a rendering");
                setFullViewport(cmd, planned.area); // as a rendering of its own would begin
            } else {
                recordBarriers(device, cmd, decl, planned.barriers);
                if (graphics) beginRendering(device, cmd, decl, planned);
            }
            if (shared) label.emplace(device, cmd, pass.name.c_str());
            if (timer) timer->beginFragments(cmd);
            if (pass.record) {
                PassContext context(cmd, frameSlot, decl, planned);
                pass.record(context);
            }
            if (timer) timer->endFragments(cmd);
            if (shared) label.reset();
            if (graphics && !continued) device.fn().cmdEndRendering(cmd);
        }
        if (timer) timer->endTime(cmd);
    }
    recordBarriers(device, cmd, decl, plan_.exits);
}

} // namespace sw::graph
