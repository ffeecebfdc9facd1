#include "soak_play.hpp"

#include "game_session.hpp"
#include "headless.hpp"
#include "transient_pool.hpp"
#include "playable_level.hpp"
#include "random_player.hpp"
#include "sim/fixed_step.hpp"
#include "ui/pause_menu.hpp"
#include "cli/json_file.hpp"

#include "post/post_effect.hpp"
#include "sw/tiers/tier.hpp"

#include <nlohmann/json.hpp>

#include <malloc.h>
#include <unistd.h>

#include <algorithm>
#include <string>
#include <vector>
#include <cstdio>
#include <fstream>
#include <memory>
#include <stdexcept>

namespace sw::game {
namespace {

constexpr double kMib = 1024.0 * 1024.0;
constexpr uint64_t kSeedOfTheLevel = 2011; // as the windowed game plays it
constexpr uint64_t kFramesPerPoolSample = 30;

double residentMib() {
    std::ifstream statm("/proc/self/statm");
    uint64_t size = 0, resident = 0;
    if (!(statm >> size >> resident)) return 0.0; // not Linux: the figure is absent, not wrong
    return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / kMib;
}

// What malloc holds for the program (glibc): apart from the resident set, which also
// counts freed memory malloc keeps, this says whether the heap itself grew.
double heapInUseMib() {
#ifdef __GLIBC__
    const struct mallinfo2 info = ::mallinfo2();
    return static_cast<double>(info.uordblks + info.hblkhd) / kMib;
#else
    return 0.0;
#endif
}

SoakSample sample(vk::Context& context, uint64_t frame) {
    const vk::AllocatorStats stats = context.allocator().stats();
    SoakSample s;
    s.frame = frame;
    s.rssMib = residentMib();
    s.heapMib = heapInUseMib();
    s.deviceUsedMib = static_cast<double>(stats.usedBytes) / kMib;
    s.deviceReservedMib = static_cast<double>(stats.reservedBytes) / kMib;
    s.liveAllocations = stats.liveAllocations;
    return s;
}

nlohmann::json sampleJson(const SoakSample& s) {
    return {{"frame", s.frame}, {"rss_mib", s.rssMib}, {"heap_mib", s.heapMib}, {"device_used_mib", s.deviceUsedMib},
            {"device_reserved_mib", s.deviceReservedMib}, {"live_allocations", s.liveAllocations}};
}

double growth(double from, double to) { return from > 0.0 ? (to - from) / from : 0.0; }

} // namespace

SoakResult playSoak(vk::Context& context, render::ShaderLibrary& shaders, const SoakOptions& options,
                    const TierOptions& tiers) {
    SoakResult result;
    RandomPlayer player(options.seed);
    const uint64_t warmup = std::max<uint64_t>(1, options.warmupFrames ? options.warmupFrames : options.frames / 10);
    render::RenderSettings settings = options.settings;
    auto session = std::make_unique<GameSession>(context, shaders, kDefaultLevelId, kSeedOfTheLevel);
    // A presentation at `tier`, as the pause menu's switch makes it (no calibration: auto
    // is chosen once, at the start).
    const auto present = [&](const std::string& tier) {
        TierOptions choice = tiers;
        choice.tier = tier;
        settings = chooseConfiguration(choice, context, shaders, session->view(), settings, session->sceneKey()).settings;
        session->applySettings(settings);
    };
    present(tiers.tier);
    // The samples are taken in the first presentation's configuration, so that growth is
    // not a tier that needs more memory than another.
    const render::RenderSettings baseline = settings;
    render::HeadlessPresenter presenter(context, session->renderer().outputExtent(), settings.framesInFlight);
    // Frames rendered in it first, with the world held, let the frame graph release what
    // the configuration before used (graph::TransientPool::kReleaseAfterUnusedFrames).
    const auto sampleAtBaseline = [&] {
        presenter.waitIdle();
        if (!(settings == baseline)) {
            settings = baseline;
            session->applySettings(settings);
        }
        for (uint64_t i = 0; i < graph::TransientPool::kReleaseAfterUnusedFrames + settings.framesInFlight + 2; ++i) {
            session->prepareFrame(1.0f, 0.0f, nullptr);
            presenter.frame(session->renderer(), false);
        }
        presenter.waitIdle();
        return sample(context, result.frames);
    };
    const PauseMenu menu{Settings{}};
    uint64_t pausedFrames = 0;
    int deathsBefore = 0;
    // The tiers a switch may ask for: those the profile allows, as the menu offers them.
    std::vector<std::string> switchable;
    for (const tiers::Tier tier : {tiers::Tier::PS11, tiers::Tier::PS20, tiers::Tier::PS30})
        if (tier <= highestAllowedTier(tiers)) switchable.emplace_back(tiers::tierName(tier));

    for (uint64_t frame = 0; frame < options.frames; ++frame) {
        const SoakAction action = pausedFrames ? SoakAction::None : player.nextFrame();
        if (action == SoakAction::Pause) {
            pausedFrames = player.pauseFrames();
            ++result.pauses;
        } else if (action != SoakAction::None) {
            presenter.waitIdle(); // as the windowed game does before a new presentation
            if (action == SoakAction::SwitchTier) {
                ++result.tierSwitches;
                present(switchable[player.pick(static_cast<uint32_t>(switchable.size()))]);
            } else {
                if (action == SoakAction::SwitchPost) {
                    ++result.postSwitches;
                    // The plain switches step on; an effect given with a file (a grade table) stays.
                    std::vector<std::string> switched;
                    std::vector<render::PostEffectChoice> post;
                    for (const auto& choice : settings.post) {
                        if (choice.argument.empty()) switched.push_back(choice.name);
                        else post.push_back(choice);
                    }
                    for (const auto& name : render::stepSwitchedPostEffects(switched, +1)) post.push_back({name, ""});
                    settings.post = post;
                } else {
                    ++result.lightingSwitches;
                    settings.ps11Lighting = settings.ps11Lighting == render::Ps11Lighting::SinglePass ? render::Ps11Lighting::Multipass
                                                                                                   : render::Ps11Lighting::SinglePass;
                }
                present(std::string(tiers::tierName(settings.tier)));
            }
        }
        uint32_t steps = 0;
        if (pausedFrames) {
            --pausedFrames;
        } else {
            for (; steps < options.stepsPerFrame; ++steps) session->step(player.nextStep());
            result.steps += steps;
        }
        session->prepareFrame(1.0f, static_cast<float>(steps) * kStepSeconds, pausedFrames ? &menu : nullptr);
        presenter.frame(session->renderer(), false);
        ++result.frames;

        if (frame % kFramesPerPoolSample == 0) {
            presenter.waitIdle();
            result.particlesInUseHighWater = std::max(result.particlesInUseHighWater, session->effects().particlesInUse());
        }
        // A death or the exit: the level starts again, as a new session (everything the
        // last one made is given back).
        const World& world = session->world();
        const bool died = world.deaths() > deathsBefore;
        if (died || world.status() == WorldStatus::Complete) {
            result.deaths += died;
            result.completions += world.status() == WorldStatus::Complete;
            ++result.restarts;
            presenter.waitIdle();
            result.particlesEmitted += session->effects().emitted();
            session.reset();
            session = std::make_unique<GameSession>(context, shaders, kDefaultLevelId, kSeedOfTheLevel);
            session->applySettings(settings);
            deathsBefore = 0;
        } else {
            deathsBefore = world.deaths();
        }
        if (frame + 1 == warmup) result.warm = sampleAtBaseline();
    }
    result.end = sampleAtBaseline();
    if (warmup >= options.frames) result.warm = result.end; // no frame after the warm-up: nothing to compare
    result.particlesEmitted += session->effects().emitted();
    result.particleCapacity = session->effects().particleCapacity();
    result.stateHash = session->world().stateHash();
    return result;
}

void writeSoakSummary(const std::filesystem::path& file, const SoakResult& result, int validationMessages) {
    nlohmann::json summary;
    summary["frames"] = result.frames;
    summary["steps"] = result.steps;
    summary["restarts"] = result.restarts;
    summary["deaths"] = result.deaths;
    summary["completions"] = result.completions;
    summary["pauses"] = result.pauses;
    summary["switches"] = {{"tier", result.tierSwitches}, {"post", result.postSwitches}, {"ps11_lighting", result.lightingSwitches}};
    summary["warm"] = sampleJson(result.warm);
    summary["end"] = sampleJson(result.end);
    summary["rss_mib"] = {{"warm", result.warm.rssMib}, {"end", result.end.rssMib}};
    summary["device_memory_mib"] = {{"warm", result.warm.deviceUsedMib}, {"end", result.end.deviceUsedMib}};
    summary["growth"] = {{"rss", growth(result.warm.rssMib, result.end.rssMib)},
                         {"heap", growth(result.warm.heapMib, result.end.heapMib)},
                         {"device_used", growth(result.warm.deviceUsedMib, result.end.deviceUsedMib)},
                         {"device_reserved", growth(result.warm.deviceReservedMib, result.end.deviceReservedMib)}};
    summary["pools"] = {{"particles_in_use_high_water", result.particlesInUseHighWater},
                        {"particle_capacity", result.particleCapacity},
                        {"particles_emitted", result.particlesEmitted}};
    char hash[17];
    std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(result.stateHash));
    summary["state_hash"] = hash;
    summary["validation_messages"] = validationMessages;
    writeJsonFile(file, summary);
}

} // namespace sw::game
