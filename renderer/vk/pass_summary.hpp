#pragma once
// What many frames of GpuTimer results come to: per pass, by name in the order passes
// first ran, the median time and the median fragment count over the frames it ran in;
// and the median of each frame's total time.
#include "gpu_timer.hpp"

#include <vector>

namespace sw::vk {

struct PassSummary {
    std::string name;
    double milliseconds = 0.0; // median over the frames that ran it
    int64_t fragments = -1;    // median fragment shader invocations; -1 where not counted
    size_t frames = 0;         // how many frames ran it
};

struct FrameSummary {
    double milliseconds = 0.0; // median of the frames' total
    std::vector<PassSummary> passes;
};

double median(std::vector<double> values);

// The frame total leaves out the first `skipFirst` frames (the first compiles pipelines
// and draws the shadow map later frames reuse), unless there are no more than that; a
// pass's medians cover every frame it ran in, so a pass that only ran then still shows.
FrameSummary summarizeFrames(const std::vector<std::vector<PassTime>>& frames, size_t skipFirst = 0);

} // namespace sw::vk
