#pragma once
// What a renderer has taken from the application's RenderWorld: each node's version its
// draws follow, and the frames it declared (whose count is the time when the world sets
// none). One frame's view comes from the world's camera, or the scene's, or a framing.
#include "gpu_scene.hpp"
#include "render_world.hpp"
#include "view.hpp"

#include <vector>

namespace sw::render {

class WorldFollower {
public:
    explicit WorldFollower(const RenderWorld& world) : world_(world), seen_(world.nodeCount(), 0) {}

    const RenderWorld& world() const { return world_; }
    // Moves, shows, hides and poses the draws of every node that changed; true when any did.
    bool follow(GpuScene& scene);
    View view(const GpuScene& scene, VkExtent2D extent) const;
    // The world's time, or 60 Hz per frame declared; counts this frame.
    double nextFrameTime();

private:
    const RenderWorld& world_;
    std::vector<uint64_t> seen_; // per node, the RenderWorld version the draws follow (0: the scene's own)
    uint64_t framesDeclared_ = 0;
};

} // namespace sw::render
