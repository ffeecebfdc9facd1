#pragma once
// A frame as declared: its resources, its passes and how each pass uses each resource.
// Plain data, so the plan (graph_plan.hpp) can be derived and tested without a device.
#include "graph_types.hpp"
#include "uses.hpp"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace sw::graph {

class PassContext;

enum class PassKind : uint8_t { Graphics, Compute, Transfer };

// What an attachment (or a transfer destination) starts the pass with.
enum class Load : uint8_t {
    Keep,    // what the version holds (LOAD): the pass draws over it
    Clear,   // cleared to the declared value
    Discard, // every pixel is written: the old contents need not be loaded
};

struct AccessDecl {
    uint32_t resource = kNoResource;
    uint32_t version = 0; // the version the pass reads, or writes over (then it leaves version + 1)
    Use use = Use::Sampled;
    VkShaderStageFlags shaderStages = 0;
    Load load = Load::Keep;
    VkClearValue clear{};
    bool writes() const { return useInfo(use).writes; }
    // Whether the pass needs what the version holds: every read, and a write that draws
    // or computes over it. (A storage or transfer write keeps what it does not write, but
    // does not need it: on a fresh resource it simply has nothing to keep.)
    bool readsContents() const {
        if (!writes()) return true;
        const bool overWhatIsThere =
            use == Use::ColorAttachment || use == Use::DepthAttachment || use == Use::StorageReadWrite;
        return overWhatIsThere && load == Load::Keep;
    }
};

struct PassDecl {
    std::string name;
    PassKind kind = PassKind::Graphics;
    std::vector<AccessDecl> accesses;
    bool sideEffects = false; // never culled: it changes something outside the graph
    std::function<void(PassContext&)> record;
};

struct ResourceDecl {
    std::string name;
    bool image = true;
    bool imported = false;
    bool importedContents = false; // version 0 holds what earlier frames left in it
    ImageInfo info;                // transient images
    VkDeviceSize size = 0;         // buffers
    // Physical resource of an import (transient ones are realised after planning).
    VkImage vkImage = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    VkImageView rawView = VK_NULL_HANDLE; // transient images with ImageInfo::rawView
    VkBuffer vkBuffer = VK_NULL_HANDLE;
    VkFormat format = VK_FORMAT_UNDEFINED;
    VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
    VkExtent2D extent{0, 0};
    ResourceHistory initial;                 // the state the frame finds it in
    ResourceHistory* keptHistory = nullptr;  // where its state is kept for the next frame
    std::optional<Use> exportUse;            // the frame leaves it so
    uint32_t exportVersion = 0;
    std::vector<uint32_t> writers; // writers[v - 1]: the pass that left version v
    uint32_t latest() const { return static_cast<uint32_t>(writers.size()); }
};

// Whether a version holds anything: a pass wrote it, or earlier frames left it.
inline bool hasContents(const ResourceDecl& resource, uint32_t version) {
    return version > 0 || resource.importedContents;
}

// Whether the writer of the version an access names must run before it, for what it holds.
inline bool dependsOnContents(const ResourceDecl& resource, const AccessDecl& access) {
    return access.version > 0 && access.load == Load::Keep && hasContents(resource, access.version);
}

struct GraphDecl {
    VkExtent2D output{0, 0};
    std::vector<ResourceDecl> resources;
    std::vector<PassDecl> passes;
};

VkImageAspectFlags aspectOf(VkFormat format);

// Whether one of `readers` (a flag per pass) needs what `version` holds, or the frame
// keeps it: an export, or the last version of a resource that outlives the frame.
bool versionWanted(const GraphDecl& decl, const std::vector<bool>& readers, uint32_t resource, uint32_t version);

} // namespace sw::graph
