#pragma once
// The frame's last passes, added by a presenter after the renderer's: a blit of the final
// colour to a swapchain image, and a copy of an image to host memory (a headless frame's
// readback, a window's screenshot), exported for the host to read after the fence.
#include "graph_builder.hpp"
#include "resources.hpp"

namespace sw::render {

// Blits `source` over all of `target` (any size: the blit scales); returns what it leaves.
graph::ImageRef declareBlit(graph::GraphBuilder& graph, const char* name, graph::ImageRef source, VkExtent2D sourceExtent,
                            graph::ImageRef target, VkExtent2D targetExtent);
// Copies all of `image` (`extent`, 4 bytes a texel) into `host`, readable once the frame's fence has signalled.
void declareReadback(graph::GraphBuilder& graph, const char* name, graph::ImageRef image, VkExtent2D extent,
                     vk::GpuBuffer& host);

} // namespace sw::render
