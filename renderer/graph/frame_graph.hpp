#pragma once
// The frame graph of one renderer: each frame is declared anew (begin(), then passes and
// resources on the builder), planned (graph_plan.hpp) and recorded: every pass between a
// timestamp pair and under a debug label, its barriers before it, graphics passes inside
// the rendering the graph begins over their attachments. Transient images live in its pool.
#include "graph_builder.hpp"
#include "graph_plan.hpp"
#include "pass_context.hpp"
#include "transient_pool.hpp"

#include "gpu_timer.hpp"

#include <string>

namespace sw::graph {

class FrameGraph {
public:
    FrameGraph(vk::Context& context, uint32_t framesInFlight);

    // A new frame's declarations over an output of `output` pixels.
    GraphBuilder& begin(VkExtent2D output);
    GraphBuilder& builder() { return builder_; }
    // Plans what was declared (throws GraphError) and records it into `cmd`; `timer` may be null.
    void execute(VkCommandBuffer cmd, uint32_t frameSlot, vk::GpuTimer* timer);

    // The last frame executed, as the graph ran it (--frame-graph).
    const GraphDecl& lastDecl() const { return builder_.decl(); }
    const FramePlan& lastPlan() const { return plan_; }
    std::string describe() const;
    size_t transientImagesCreated() const { return pool_.imagesCreated(); }
    size_t transientImagesHeld() const { return pool_.imagesHeld(); }

private:
    void realiseTransients();
    void record(VkCommandBuffer cmd, uint32_t frameSlot, vk::GpuTimer* timer);

    vk::Context& context_;
    TransientPool pool_;
    GraphBuilder builder_;
    FramePlan plan_;
    std::vector<ResourceHistory*> histories_; // per resource: where the frame leaves its state
};

// The listing of a planned frame: passes in execution order, what each reads and writes and
// the barriers before it, then the culled passes and why.
std::string describeFrame(const GraphDecl& decl, const FramePlan& plan);

} // namespace sw::graph
