#include "headless_play.hpp"

#include "headless.hpp"
#include "game_session.hpp"
#include "sim/fixed_step.hpp"
#include "cli/json_file.hpp"
#include "cli/post_effect_options.hpp"

#include "sw/tiers/tier.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace sw::game {

PlayResult playHeadless(vk::Context& context, render::ShaderLibrary& shaders, const Replay& replay,
                        const PlayOptions& options, const TierOptions& tiers) {
    GameSession session(context, shaders, replay.levelId, replay.seed);
    PlayResult result;
    TierChoice choice = chooseConfiguration(tiers, context, shaders, session.view(), options.settings, session.sceneKey());
    result.settings = choice.settings;
    result.front = std::move(choice.front);
    result.tier = std::string(tiers::tierName(result.settings.tier));
    noteUnavailablePostEffects(result.settings.post, result.settings.tier);
    session.applySettings(result.settings);
    render::HeadlessPresenter presenter(context, session.renderer().outputExtent(), result.settings.framesInFlight,
                                        vk::FrameRing::kHistoryFrames);
    std::vector<double> frameMs;
    size_t input = 0;
    const World& world = session.world();
    auto finished = [&] {
        return world.status() == WorldStatus::Complete || input >= replay.frames.size() ||
               world.stepCount() >= options.timeoutSteps;
    };
    while (!finished()) {
        const auto start = std::chrono::steady_clock::now();
        uint32_t steps = 0;
        for (; steps < options.stepsPerFrame && !finished(); ++steps) session.step(replay.frames[input++]);
        // Headless frames fall on step boundaries: the interpolation is at its end.
        session.prepareFrame(1.0f, static_cast<float>(steps) * kStepSeconds, nullptr);
        const bool screenshot = options.screenshotEvery && result.frames % options.screenshotEvery == 0;
        const auto image = presenter.frame(session.renderer(), screenshot);
        if (image) {
            char name[64];
            std::snprintf(name, sizeof name, "frame-%06llu.png", static_cast<unsigned long long>(result.frames));
            const auto path = options.screenshotDir / name;
            render::writePng(path, *image);
            result.screenshots.push_back(path.string());
        }
        ++result.frames;
        frameMs.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    presenter.waitIdle();
    result.frameGraph = presenter.graph().describe();
    const vk::FrameSummary gpu = vk::summarizeFrames(presenter.ring().history());
    result.gpuMsPerFrame = gpu.milliseconds;
    result.gpuPasses = gpu.passes;
    result.particlesEmitted = session.effects().emitted();
    result.particleFrames = session.effects().framesSimulated();
    result.bloodFrames = session.blood().framesSimulated();
    result.bloodDryingPasses = session.blood().dryingPasses();
    result.bloodUnits = session.blood().unitsOnTheLevel();
    result.steps = world.stepCount();
    result.stateHash = world.stateHash();
    result.deaths = world.deaths();
    result.result = world.status() == WorldStatus::Complete ? "complete"
                    : !world.player().alive()              ? "died"
                                                           : "timeout";
    if (!frameMs.empty()) {
        std::nth_element(frameMs.begin(), frameMs.begin() + long(frameMs.size() / 2), frameMs.end());
        result.msPerFrame = frameMs[frameMs.size() / 2];
    }
    return result;
}

void writePlaySummary(const std::filesystem::path& file, const PlayResult& result, int validationMessages) {
    nlohmann::json summary;
    summary["tier"] = result.tier;
    summary["ps11_lighting"] = render::ps11LightingName(result.settings.ps11Lighting);
    summary["render_scale"] = settingForJson(result.settings.renderScale);
    summary["result"] = result.result;
    summary["frames"] = result.frames;
    summary["steps"] = result.steps;
    char hash[17];
    std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(result.stateHash));
    summary["state_hash"] = hash;
    summary["deaths"] = result.deaths;
    summary["ms_per_frame"] = result.msPerFrame;
    summary["gpu_ms_per_frame"] = result.gpuMsPerFrame;
    nlohmann::json passes = nlohmann::json::object();
    nlohmann::json fragments = nlohmann::json::object();
    for (const vk::PassSummary& pass : result.gpuPasses) {
        passes[pass.name] = pass.milliseconds;
        if (pass.fragments >= 0) fragments[pass.name] = pass.fragments;
    }
    summary["gpu_ms_per_pass"] = passes;
    // Fragments shaded per pass (median), where the device counts them: over width x height, the overdraw.
    summary["fragments_per_pass"] = fragments;
    summary["particles_emitted"] = result.particlesEmitted;
    summary["particle_frames"] = result.particleFrames;
    summary["blood_frames"] = result.bloodFrames;
    summary["blood_drying_passes"] = result.bloodDryingPasses;
    summary["blood_units"] = result.bloodUnits;
    summary["width"] = result.settings.width;
    summary["height"] = result.settings.height;
    summary["screenshots"] = result.screenshots;
    if (result.front) summary["auto"] = frontJson(*result.front);
    summary["validation_messages"] = validationMessages;
    writeJsonFile(file, summary);
}

} // namespace sw::game
