#pragma once
// Draws an OverlayList over a frame: one instanced draw of screen-space quads, alpha
// blended (premultiplied), no depth test. declare() adds it to a frame as the pass
// "overlay" over frame.color; record() draws it inside a dynamic-rendering pass whose
// formats were given at construction, after everything it should cover.
#include "frame_state.hpp"
#include "overlay_list.hpp"
#include "shader_library.hpp"

#include "resources.hpp"
#include "single_set.hpp"

#include <vector>

namespace sw::render {

class OverlayPass {
public:
    static constexpr uint32_t kMaxQuads = 4096;

    OverlayPass(vk::Context& context, ShaderLibrary& shaders, tiers::Tier tier, VkFormat colorFormat,
                VkFormat depthFormat, uint32_t framesInFlight);

    // Over frame.color, unless the list is empty; the list is copied as it is now.
    void declare(FrameState& frame, const OverlayList& list);
    // `slotIndex` names the frame in flight whose buffer this frame may overwrite;
    // quads past kMaxQuads are dropped (and counted).
    void record(VkCommandBuffer cmd, uint32_t slotIndex, VkExtent2D target, const OverlayList& list);
    uint64_t droppedQuads() const { return dropped_; }

private:
    vk::Context& context_;
    vk::GpuImage atlas_;
    vk::Sampler sampler_;
    vk::SingleSet set_;
    vk::StoredPipeline pipeline_;
    vk::GpuBuffer corners_;
    std::vector<vk::GpuBuffer> instances_; // one per frame in flight, host-written
    uint64_t dropped_ = 0;
};

} // namespace sw::render
