#pragma once
// The soak: `sweetwater --headless --random-input SEED --frames N` plays the level for N
// frames with a seeded random player (random_player.hpp), restarting the level whenever
// the player dies or reaches the exit, pausing, and switching the tier, the post effects
// and the ps1.1 lighting as the pause menu does. It measures what a long session must not
// grow: the process's resident memory, the device memory the renderer holds, and the
// particle pool's use, at the end of the warm-up and at the end.
#include "context.hpp"
#include "render_settings.hpp"
#include "shader_library.hpp"
#include "soak_screen.hpp"
#include "../cli/tier_selection.hpp"

#include <cstdint>
#include <filesystem>
#include <vector>

namespace sw::game {

struct SoakOptions {
    render::RenderSettings settings; // the first presentation's (its tier from the TierOptions)
    uint64_t seed = 1;
    uint64_t frames = 2000;
    uint32_t stepsPerFrame = 2; // the headless 30 Hz frame rate
    // The first frames fill what a session fills once (shader variants, pipelines, the
    // blood field's first wet tiles); growth is measured from their end. 0: a tenth.
    uint64_t warmupFrames = 0;
    // The warm-up first plays this many frames in each configuration the switches reach
    // (0: no tour; the random switches alone see them).
    uint32_t tourFramesPerConfiguration = 8;
    // Samples taken on the way (in whatever configuration is shown), for the trend.
    uint32_t seriesSamples = 50;
};

// The resident set by kind of mapping, in MiB (soak_play.cpp says which is which).
struct ResidentParts {
    double heapSegmentMib = 0.0, anonymousMib = 0.0, compiledCodeMib = 0.0, sharedMib = 0.0, filesMib = 0.0;
};

// What the soak watches, at one moment.
struct SoakSample {
    uint64_t frame = 0;
    double rssMib = 0.0;          // the process's resident set; at warm and end, once malloc has returned what it keeps freed
    double rssWithFreedMib = 0.0; // at warm and end, the same before that; in the series (never trimmed) the same as rssMib
    double heapMib = 0.0;         // what malloc has handed out and not had back (glibc)
    double heapFreeMib = 0.0;     // what it has had back and keeps
    ResidentParts resident;       // the resident set by kind of mapping
    double deviceUsedMib = 0.0;   // sub-allocated device memory in use (vk::Allocator)
    double deviceReservedMib = 0.0; // the blocks it holds from the driver
    uint32_t liveAllocations = 0;
    uint32_t shaderVariants = 0; // compiled so far (each kept for the life of the library)
    uint32_t pipelinesBuilt = 0; // by the driver so far: after the warm-up's tour, none should be
    uint32_t pipelinesHeld = 0;  // in the context's store
    uint32_t restarts = 0, switches = 0; // so far: what the growth between two samples went with
};

struct SoakResult {
    uint64_t frames = 0, steps = 0;
    uint32_t restarts = 0, deaths = 0, completions = 0;
    uint64_t seed = 0;
    uint32_t pauses = 0, tierSwitches = 0, postSwitches = 0, lightingSwitches = 0;
    bool windowed = false;
    uint32_t resizes = 0, minimises = 0, swapchainRecreations = 0, framesNotDrawn = 0; // in a window
    uint32_t tourConfigurations = 0; // the warm-up's tour
    SoakSample warm, end;
    std::vector<SoakSample> series; // every frames / seriesSamples frames, as it plays
    uint32_t particlesInUseHighWater = 0; // of the pool's capacity, over the samples (every second)
    uint32_t particleCapacity = 0;
    uint64_t particlesEmitted = 0;
    uint64_t stateHash = 0; // the last session's world
};

// The frames the warm-up's tour plays, and the whole warm-up (at least the tour and one
// frame): the command line refuses a soak that would measure nothing after it.
uint64_t soakTourFrames(const SoakOptions& options, const TierOptions& tiers);
uint64_t soakWarmupFrames(const SoakOptions& options, const TierOptions& tiers);

SoakResult playSoak(vk::Context& context, render::ShaderLibrary& shaders, SoakScreen& screen, const SoakOptions& options,
                    const TierOptions& tiers);

// `--summary` for a soak: the counts, the two samples, their growth and the validation count.
void writeSoakSummary(const std::filesystem::path& file, const SoakResult& result, bool validation, int validationMessages);

} // namespace sw::game
