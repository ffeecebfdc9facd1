#pragma once
// The headless presentation path: no GLFW, no surface; frames go to the offscreen
// target and the last one is read back into host memory.
#include "image_file.hpp"
#include "scene_renderer.hpp"

namespace sw::render {

struct HeadlessResult {
    Rgba8Image image;
    std::vector<vk::PassTime> passTimes; // of the last frame
    std::vector<std::vector<vk::PassTime>> frameTimes; // every frame's, oldest first
    double cpuMsPerFrame = 0.0;          // median wall time per frame
    FrameStatistics statistics;
};

HeadlessResult renderHeadless(vk::Context& context, SceneRenderer& renderer, uint32_t frames);

} // namespace sw::render
