#include "auto_calibration.hpp"

#include "headless.hpp"
#include "pass_summary.hpp"
#include "perceptual_error.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>

namespace sw::game {
namespace {

// Six frames: the first two compile pipelines and draw the shadow map the rest reuse.
constexpr uint32_t kCalibrationFrames = 6;
constexpr size_t kWarmUpFrames = 2;
constexpr Configuration kReference{tiers::Tier::PS30, render::Ps11Lighting::SinglePass, 1.0f};

render::HeadlessResult renderConfiguration(vk::Context& context, render::ShaderLibrary& shaders, const render::RenderWorld& world,
                                           const render::RenderSettings& base, const Configuration& configuration) {
    render::RenderSettings settings = base;
    applyConfiguration(configuration, settings);
    render::SceneRenderer renderer(context, shaders, world, settings);
    return render::renderHeadless(context, renderer, kCalibrationFrames);
}

} // namespace

std::vector<FrontEntry> measureCandidates(vk::Context& context, render::ShaderLibrary& shaders, const render::RenderWorld& world,
                                          const render::RenderSettings& base, const std::vector<Configuration>& candidates) {
    const auto start = std::chrono::steady_clock::now();
    const auto gpuMs = [](const render::HeadlessResult& result) {
        return vk::summarizeFrames(result.frameTimes, kWarmUpFrames).milliseconds;
    };
    std::optional<render::PerceptualReference> reference;
    if (candidates.empty() || !(candidates.front() == kReference))
        reference.emplace(renderConfiguration(context, shaders, world, base, kReference).image);
    std::vector<FrontEntry> entries;
    for (const Configuration& candidate : candidates) {
        const render::HeadlessResult result = renderConfiguration(context, shaders, world, base, candidate);
        FrontEntry entry{candidate, gpuMs(result), 0.0, false};
        if (!reference) reference.emplace(result.image);
        else entry.error = reference->compare(result.image).mean;
        entries.push_back(entry);
    }
    // A device's time drifts while it is measured (a CPU driver's most of all): a second
    // round in the reverse order, and each candidate keeps its faster round, the one
    // less disturbed.
    for (size_t i = entries.size(); i-- > 0;) {
        FrontEntry& entry = entries[i];
        entry.ms = std::min(entry.ms, gpuMs(renderConfiguration(context, shaders, world, base, entry.configuration)));
    }
    for (const FrontEntry& entry : entries)
        std::printf("auto: measured %-22s %8.2f ms  error %.4f\n", describe(entry.configuration).c_str(), entry.ms, entry.error);
    std::printf("auto: measured %zu configurations in %.1f s\n", entries.size(),
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    return entries;
}

} // namespace sw::game
