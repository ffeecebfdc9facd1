#include "final_copy_pass.hpp"

#include "pass_context.hpp"

namespace sw::render {

graph::ImageRef declareBlit(graph::GraphBuilder& graph, const char* name, graph::ImageRef source, VkExtent2D sourceExtent,
                            graph::ImageRef target, VkExtent2D targetExtent) {
    graph::PassBuilder blit = graph.addPass(name, graph::PassKind::Transfer);
    blit.read(source, graph::Use::TransferSource);
    const graph::ImageRef written = blit.write(target, graph::Use::TransferDestination, graph::Load::Discard);
    blit.record([source, written, sourceExtent, targetExtent](graph::PassContext& context) {
        VkImageBlit region{};
        region.srcSubresource = region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.srcOffsets[1] = {static_cast<int32_t>(sourceExtent.width), static_cast<int32_t>(sourceExtent.height), 1};
        region.dstOffsets[1] = {static_cast<int32_t>(targetExtent.width), static_cast<int32_t>(targetExtent.height), 1};
        vkCmdBlitImage(context.cmd(), context.image(source), context.layout(source), context.image(written),
                       context.layout(written), 1, &region, VK_FILTER_NEAREST);
    });
    return written;
}

void declareReadback(graph::GraphBuilder& graph, const char* name, graph::ImageRef image, VkExtent2D extent,
                     vk::GpuBuffer& host) {
    graph::PassBuilder copy = graph.addPass(name, graph::PassKind::Transfer);
    copy.read(image, graph::Use::TransferSource);
    const graph::BufferRef buffer =
        copy.write(graph.importBuffer(name, {host.get(), host.size(), &host.history()}), graph::Use::TransferDestination);
    copy.record([image, buffer, extent](graph::PassContext& context) {
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {extent.width, extent.height, 1};
        vkCmdCopyImageToBuffer(context.cmd(), context.image(image), context.layout(image), context.buffer(buffer), 1, &region);
    });
    graph.exportBuffer(buffer, graph::Use::HostRead);
}

} // namespace sw::render
