#pragma once
// What a frame graph is made of: references to versions of images and buffers, the
// description of a transient image, and what the graph remembers of a resource between
// passes and between frames.
#include "resource_history.hpp"

#include <vulkan/vulkan.h>

#include <cstdint>
#include <limits>

namespace sw::graph {

inline constexpr uint32_t kNoResource = std::numeric_limits<uint32_t>::max();

// A resource as one pass leaves it: writing it makes a new version, so a reader names
// exactly the contents it wants, and two passes that write the same version are two
// writers with no order between them.
struct ImageRef {
    uint32_t resource = kNoResource;
    uint32_t version = 0;
    bool valid() const { return resource != kNoResource; }
    auto operator<=>(const ImageRef&) const = default;
};

struct BufferRef {
    uint32_t resource = kNoResource;
    uint32_t version = 0;
    bool valid() const { return resource != kNoResource; }
    auto operator<=>(const BufferRef&) const = default;
};

// A transient image: created by the graph, its size a fraction of the frame's output
// (or fixed), its usage whatever the passes that touch it need. Re-created when the
// output's size changes.
struct ImageInfo {
    VkFormat format = VK_FORMAT_R8G8B8A8_SRGB;
    float scale = 1.0f;        // of the output's width and height, at least one texel
    VkExtent2D fixed{0, 0};    // when non-zero, this size whatever the output
    // Also viewed as UNORM (PassContext::rawView): an sRGB image's bytes read without the
    // decode, for taps that need no linear light (an edge detector's neighbours).
    bool rawView = false;
    bool operator==(const ImageInfo& o) const {
        return format == o.format && scale == o.scale && fixed.width == o.fixed.width && fixed.height == o.fixed.height &&
               rawView == o.rawView;
    }
};

// What the graph remembers of a resource between passes and frames (vk::ResourceHistory).
using ResourceHistory = vk::ResourceHistory;

} // namespace sw::graph
