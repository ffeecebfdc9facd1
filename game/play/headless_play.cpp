#include "headless_play.hpp"

#include "headless.hpp"
#include "game_effects.hpp"
#include "hud_layer.hpp"
#include "level_scene.hpp"
#include "sim/fixed_step.hpp"

#include "sw/tiers/tier.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace sw::game {

PlayResult playHeadless(vk::Context& context, render::ShaderLibrary& shaders, const Replay& replay,
                        const PlayOptions& options) {
    const PlayableLevel playable = loadPlayableLevel(replay.levelId);
    World world(playable.level, loadShippedWeapons(), replay.seed);
    const CharacterRigs rigs = loadCharacterRigs();
    const LevelScene level = buildLevelScene(world, playable, rigs);
    render::RendererOptions rendererOptions;
    rendererOptions.width = options.width;
    rendererOptions.height = options.height;
    rendererOptions.tier = options.tier;
    rendererOptions.post = options.post;
    render::SceneRenderer renderer(context, shaders, level.scene, rendererOptions);
    HudLayer hud(context, shaders, renderer);
    CharacterPresenter characters(rigs, level.player, level.enemies);
    LevelBlood blood(context, level.scene);
    GameEffects effects(context, shaders, renderer, world, &blood);

    render::HeadlessPresenter presenter(context, renderer.outputExtent(), rendererOptions.framesInFlight);
    PlayResult result;
    std::vector<double> frameMs;
    size_t input = 0;
    auto finished = [&] {
        return world.status() == WorldStatus::Complete || input >= replay.frames.size() ||
               world.stepCount() >= options.timeoutSteps;
    };
    while (!finished()) {
        const auto start = std::chrono::steady_clock::now();
        uint32_t steps = 0;
        for (; steps < options.stepsPerFrame && !finished(); ++steps) {
            world.step(replay.frames[input++]);
            hud.observeStep(world);
            characters.observeStep(world);
            effects.observeStep(world);
        }
        // Headless frames fall on step boundaries: the interpolation is at its end.
        updateLevelScene(renderer, level, world, 1.0f);
        characters.present(renderer, world, 1.0f, static_cast<float>(steps) * kStepSeconds);
        effects.beginFrame(static_cast<float>(steps) * kStepSeconds);
        hud.compose(world, nullptr);
        const bool screenshot = options.screenshotEvery && result.frames % options.screenshotEvery == 0;
        const auto image = presenter.frame(renderer, screenshot);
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
    result.particlesEmitted = effects.emitted();
    result.particleFrames = effects.framesSimulated();
    result.bloodFrames = blood.framesSimulated();
    result.bloodDryingPasses = blood.dryingPasses();
    result.bloodUnits = blood.unitsOnTheLevel();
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

void writePlaySummary(const std::filesystem::path& file, const PlayOptions& options, const PlayResult& result,
                      int validationMessages) {
    nlohmann::json summary;
    summary["tier"] = std::string(tiers::tierName(options.tier));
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
    summary["width"] = options.width;
    summary["height"] = options.height;
    summary["screenshots"] = result.screenshots;
    summary["validation_messages"] = validationMessages;
    std::error_code error;
    if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path(), error);
    const auto temp = file.string() + ".part";
    {
        std::ofstream out(temp);
        out << summary.dump(2) << "\n";
        if (!out) throw std::runtime_error(file.string() + ": cannot write the summary");
    }
    std::filesystem::rename(temp, file, error);
    if (error) throw std::runtime_error(file.string() + ": cannot write the summary: " + error.message());
}

} // namespace sw::game
