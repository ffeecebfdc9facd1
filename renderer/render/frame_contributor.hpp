#pragma once
// Work an application adds to each frame a renderer declares: simulations (compute
// passes) and what they give the scene's passes (the blood field the film shows, blended
// draws), and what goes over the finished frame (a HUD).
#include "frame_state.hpp"

namespace sw::render {

class FrameContributor {
public:
    virtual ~FrameContributor() = default;
    // Before the scene's passes: the view, lights and draws in view are known.
    virtual void beforeScene(FrameState&) {}
    // After the post effects: frame.color is the finished frame.
    virtual void afterPost(FrameState&) {}
};

} // namespace sw::render
