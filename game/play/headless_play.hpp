#pragma once
// Plays a replay through the game and the renderer without a window: every input step
// is simulated, frames are rendered at a fixed rate, screenshots taken every N frames,
// and a summary written (the game's `--headless` mode and the bundled demo).
#include "context.hpp"
#include "pass_summary.hpp"
#include "render_settings.hpp"
#include "shader_library.hpp"
#include "sim/replay_file.hpp"
#include "../cli/tier_selection.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace sw::game {

struct PlayOptions {
    render::RenderSettings settings; // the tier is chosen from the TierOptions given with them
    uint32_t stepsPerFrame = 2;       // a 30 Hz headless frame rate; the physics runs at 60 Hz
    uint32_t screenshotEvery = 0;     // 0: none
    std::filesystem::path screenshotDir;
    uint64_t timeoutSteps = 60 * 60 * 10; // ten minutes of game time
};

struct PlayResult {
    render::RenderSettings settings; // as played, the tier chosen
    std::string tier;
    std::optional<AutoFront> front; // what --tier auto measured or read
    std::string result; // "complete", "died" or "timeout"
    uint64_t frames = 0;
    uint64_t steps = 0;
    uint64_t stateHash = 0;
    int deaths = 0;
    double msPerFrame = 0.0; // median wall time of a frame (simulation + rendering)
    double gpuMsPerFrame = 0.0; // median GPU time of a frame, from timestamps
    std::vector<vk::PassSummary> gpuPasses; // median time and fragments per pass, in frame order
    std::vector<std::string> screenshots;
    uint64_t particlesEmitted = 0;
    uint64_t particleFrames = 0; // frames whose particle simulation ran (the rest had nothing alive)
    uint64_t bloodFrames = 0;    // frames whose blood field ran (the rest had nothing that could move)
    uint64_t bloodDryingPasses = 0; // while it slept: drying alone, every few seconds until nothing is wet
    double bloodUnits = 0.0;     // blood on the level's hull at the end, wet and dried
    std::string frameGraph;      // the last frame as the graph ran it (graph::describeFrame)
};

// Plays `replay` at the tier `tiers` asks for (auto calibrates on the level itself).
PlayResult playHeadless(vk::Context& context, render::ShaderLibrary& shaders, const Replay& replay,
                        const PlayOptions& options, const TierOptions& tiers);

void writePlaySummary(const std::filesystem::path& file, const PlayResult& result, int validationMessages);

} // namespace sw::game
