#include "tier_selection.hpp"

#include "headless.hpp"

#include "sw/tiers/profiles.hpp"

#include <cstdio>
#include <stdexcept>

namespace sw::game {

void addTierOptions(CLI::App& command, TierOptions& options) {
    command.add_option("--tier", options.tier, "shader tier: ps1.1, ps2.0, ps3.0 or auto (default ps3.0)")
        ->check(CLI::IsMember({"ps1.1", "ps2.0", "ps3.0", "auto"}));
    command.add_option("--profile", options.profile, "hardware profile that clamps the highest tier: geforce4, geforcefx, geforce6")
        ->check(CLI::IsMember({"geforce4", "geforcefx", "geforce6"}));
    command.add_option("--target-fps", options.targetFps, "frame rate that --tier auto must sustain (default 60)")
        ->check(CLI::Range(1.0, 1000.0));
}

tiers::Tier highestAllowedTier(const TierOptions& options) {
    if (options.profile.empty()) return tiers::Tier::PS30;
    const auto profile = tiers::findProfile(options.profile);
    const tiers::Tier highest = profile->highestTier;
    if (options.tier != "auto" && *tiers::parseTier(options.tier) > highest)
        throw std::runtime_error("--tier " + options.tier + " is above what --profile " + options.profile + " (" +
                                 std::string(profile->hardware) + ") supports: at most " +
                                 std::string(tiers::tierName(highest)));
    return highest;
}

tiers::Tier chooseTier(const TierOptions& options, vk::Context& context, render::ShaderLibrary& shaders,
                       const render::RenderWorld& world, const render::RenderSettings& base) {
    const tiers::Tier highest = highestAllowedTier(options);
    if (options.tier != "auto") return *tiers::parseTier(options.tier);
    const double budgetMs = 1000.0 / options.targetFps;
    for (int t = static_cast<int>(highest); t >= 0; --t) {
        render::RenderSettings candidate = base;
        candidate.tier = static_cast<tiers::Tier>(t);
        render::SceneRenderer renderer(context, shaders, world, candidate);
        const auto result = render::renderHeadless(context, renderer, 4);
        double gpuMs = 0.0;
        for (const auto& pass : result.passTimes) gpuMs += pass.milliseconds;
        const bool fits = gpuMs <= budgetMs;
        const std::string name(tiers::tierName(candidate.tier));
        std::printf("auto: %s takes %.2f ms of GPU time per frame, budget %.2f ms (%.0f fps): %s\n", name.c_str(), gpuMs,
                    budgetMs, options.targetFps, fits ? "fits" : "too slow");
        if (fits || t == 0) {
            std::printf("auto: chose %s%s\n", name.c_str(), fits ? "" : " (the lowest tier; nothing fits the budget)");
            return candidate.tier;
        }
    }
    return tiers::Tier::PS11;
}

} // namespace sw::game
