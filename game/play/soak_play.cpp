#include "soak_play.hpp"

#include "cli/json_file.hpp"
#include "freed_memory.hpp"
#include "game_session.hpp"
#include "headless.hpp"
#include "playable_level.hpp"
#include "random_player.hpp"
#include "sim/fixed_step.hpp"
#include "transient_pool.hpp"
#include "ui/pause_menu.hpp"

#include "post/post_effect.hpp"
#include "sw/tiers/tier.hpp"

#include <nlohmann/json.hpp>

#ifdef __GLIBC__
#include <malloc.h>
#endif
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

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

// Where the resident set is, by kind of mapping (/proc/self/smaps): the heap segment,
// other anonymous memory (malloc's thread arenas and large blocks, the driver's own),
// anonymous executable memory (llvmpipe's compiled shaders), shared memory (memfd, SysV:
// the driver's and the X server's buffers) and files (the program and its libraries).
ResidentParts residentParts() {
    ResidentParts parts;
    std::ifstream smaps("/proc/self/smaps");
    std::string line;
    double* into = nullptr;
    while (std::getline(smaps, line)) {
        const size_t dash = line.find('-');
        if (dash != std::string::npos && dash > 0 && line.find_first_not_of("0123456789abcdef") == dash) {
            // "start-end perms offset dev inode [path]"
            std::istringstream fields(line);
            std::string range, perms, offset, dev, inode, path;
            fields >> range >> perms >> offset >> dev >> inode;
            std::getline(fields >> std::ws, path);
            const bool anonymous = path.empty() || path[0] == '[';
            if (path == "[heap]") into = &parts.heapSegmentMib;
            else if (anonymous && perms.find('x') != std::string::npos) into = &parts.compiledCodeMib;
            else if (anonymous) into = &parts.anonymousMib;
            else if (path.rfind("/memfd:", 0) == 0 || path.rfind("/SYSV", 0) == 0 || path.rfind("/dev/shm", 0) == 0)
                into = &parts.sharedMib;
            else into = &parts.filesMib;
        } else if (into && line.rfind("Rss:", 0) == 0) {
            *into += static_cast<double>(std::stoull(line.substr(4))) / 1024.0;
        }
    }
    return parts;
}

// What malloc holds for the program (glibc, every arena): apart from the resident set,
// which also counts freed memory malloc keeps, this says whether the heap itself grew;
// the free part says how much of the resident set is malloc keeping freed memory.
struct HeapMib {
    double inUse = 0.0, free = 0.0;
};
HeapMib heapMib() {
#ifdef __GLIBC__
    const struct mallinfo2 info = ::mallinfo2();
    return {static_cast<double>(info.uordblks + info.hblkhd) / kMib, static_cast<double>(info.fordblks) / kMib};
#else
    return {};
#endif
}

SoakSample sample(vk::Context& context, uint64_t frame) {
    const vk::AllocatorStats stats = context.allocator().stats();
    SoakSample s;
    s.frame = frame;
    s.rssMib = residentMib();
    const HeapMib heap = heapMib();
    s.heapMib = heap.inUse;
    s.heapFreeMib = heap.free;
    s.resident = residentParts();
    s.deviceUsedMib = static_cast<double>(stats.usedBytes) / kMib;
    s.deviceReservedMib = static_cast<double>(stats.reservedBytes) / kMib;
    s.liveAllocations = stats.liveAllocations;
    return s;
}

nlohmann::json sampleJson(const SoakSample& s) {
    return {{"frame", s.frame}, {"rss_mib", s.rssMib}, {"rss_with_freed_mib", s.rssWithFreedMib}, {"heap_mib", s.heapMib}, {"heap_free_mib", s.heapFreeMib},
            {"device_used_mib", s.deviceUsedMib}, {"device_reserved_mib", s.deviceReservedMib}, {"live_allocations", s.liveAllocations},
            {"shader_variants", s.shaderVariants}, {"pipelines_built", s.pipelinesBuilt}, {"pipelines_held", s.pipelinesHeld},
            {"restarts", s.restarts}, {"switches", s.switches},
            {"resident_parts_mib", {{"heap_segment", s.resident.heapSegmentMib}, {"anonymous", s.resident.anonymousMib},
                                    {"compiled_code", s.resident.compiledCodeMib}, {"shared", s.resident.sharedMib},
                                    {"files", s.resident.filesMib}}}};
}

double growth(double from, double to) { return from > 0.0 ? (to - from) / from : 0.0; }

// `post` with its plain switches replaced by `switched`; an effect given with a file (a
// grade table) stays.
std::vector<render::PostEffectChoice> withSwitchedPost(const std::vector<render::PostEffectChoice>& post,
                                                       const std::vector<std::string>& switched) {
    std::vector<render::PostEffectChoice> next;
    for (const auto& choice : post)
        if (!choice.argument.empty()) next.push_back(choice);
    for (const auto& name : switched) next.push_back({name, ""});
    return next;
}

// The tiers a switch may ask for: those the profile allows, as the menu offers them.
std::vector<std::string> switchableTiers(const TierOptions& tiers) {
    std::vector<std::string> switchable;
    for (const tiers::Tier tier : {tiers::Tier::PS11, tiers::Tier::PS20, tiers::Tier::PS30})
        if (tier <= highestAllowedTier(tiers)) switchable.emplace_back(tiers::tierName(tier));
    return switchable;
}

// The warm-up opens with a tour of every configuration the switches reach (each tier,
// each set of switched post effects, both ps1.1 lightings), a few frames of play each,
// so that what the first sight of one costs (its pipelines, the driver's compiled code)
// is paid before growth is measured.
struct TourStop {
    std::string tier;
    std::vector<std::string> post;
    render::Ps11Lighting lighting;
};

std::vector<TourStop> tourOf(const SoakOptions& options, const TierOptions& tiers) {
    std::vector<TourStop> tour;
    if (!options.tourFramesPerConfiguration) return tour;
    std::vector<std::vector<std::string>> postSets{{}};
    for (auto next = render::stepSwitchedPostEffects({}, +1); !next.empty(); next = render::stepSwitchedPostEffects(next, +1))
        postSets.push_back(next);
    for (const std::string& tier : switchableTiers(tiers))
        for (const render::Ps11Lighting lighting : {render::Ps11Lighting::SinglePass, render::Ps11Lighting::Multipass})
            if (tier == tiers::tierName(tiers::Tier::PS11) || lighting == options.settings.ps11Lighting)
                for (const auto& post : postSets) tour.push_back({tier, post, lighting});
    return tour;
}

} // namespace

uint64_t soakTourFrames(const SoakOptions& options, const TierOptions& tiers) {
    return tourOf(options, tiers).size() * options.tourFramesPerConfiguration;
}

uint64_t soakWarmupFrames(const SoakOptions& options, const TierOptions& tiers) {
    return std::max<uint64_t>(soakTourFrames(options, tiers) + 1,
                              options.warmupFrames ? options.warmupFrames : options.frames / 10);
}

SoakResult playSoak(vk::Context& context, render::ShaderLibrary& shaders, SoakScreen& screen, const SoakOptions& options,
                    const TierOptions& tiers) {
    SoakResult result;
    result.seed = options.seed;
    result.windowed = screen.hasWindow();
    RandomPlayer player(options.seed, screen.hasWindow());
    render::RenderSettings settings = options.settings;
    const std::shared_ptr<const GameAssets> assets = loadGameAssets(kDefaultLevelId); // once: a restart loads nothing
    auto session = std::make_unique<GameSession>(context, shaders, assets, kSeedOfTheLevel);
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
    const auto sampleNow = [&] {
        SoakSample s = sample(context, result.frames);
        s.rssWithFreedMib = s.rssMib; // as it plays: nothing returned first (a baseline sample says otherwise)
        s.shaderVariants = static_cast<uint32_t>(shaders.variantCount());
        const vk::PipelineStoreCounts pipelines = context.pipelines().counts();
        s.pipelinesBuilt = pipelines.pipelinesBuilt;
        s.pipelinesHeld = pipelines.pipelinesHeld;
        s.restarts = result.restarts;
        s.switches = result.tierSwitches + result.postSwitches + result.lightingSwitches;
        return s;
    };
    uint64_t minimisedFrames = 0; // left of a minimise
    uint64_t pausedFrames = 0;
    int deathsBefore = 0;
    // The level again, as a new session: everything the last one made is given back.
    const auto restart = [&] {
        screen.waitIdle();
        result.particlesEmitted += session->effects().emitted();
        session.reset();
        returnFreedMemory();
        session = std::make_unique<GameSession>(context, shaders, assets, kSeedOfTheLevel);
        session->applySettings(settings);
    };
    // Both samples see the game in the same state: a fresh session in the first
    // configuration and size, so that what differs is only what the process kept. Frames
    // rendered in it first, with the world held, let the frame graph release what the
    // configuration before used (graph::TransientPool::kReleaseAfterUnusedFrames).
    const auto sampleAtBaseline = [&] {
        screen.waitIdle();
        screen.restoreFirstSize();
        minimisedFrames = 0;
        pausedFrames = 0;
        settings = baseline;
        restart();
        deathsBefore = 0;
        for (uint64_t i = 0; i < graph::TransientPool::kReleaseAfterUnusedFrames + settings.framesInFlight + 2; ++i) {
            session->prepareFrame(1.0f, 0.0f, nullptr);
            screen.show(session->renderer());
        }
        screen.waitIdle();
        // What malloc keeps of freed memory (the new session's pipeline builds churn
        // through tens of MiB) is not what the process holds: it is returned first, and
        // the resident set before that is kept beside it.
        const double withFreed = residentMib();
        returnFreedMemory();
        SoakSample s = sampleNow();
        s.rssWithFreedMib = withFreed;
        return s;
    };
    const PauseMenu menu{Settings{}};
    const std::vector<std::string> switchable = switchableTiers(tiers);
    const std::vector<TourStop> tour = tourOf(options, tiers);
    result.tourConfigurations = static_cast<uint32_t>(tour.size());
    const uint64_t tourFrames = soakTourFrames(options, tiers);
    const uint64_t warmup = soakWarmupFrames(options, tiers);

    for (uint64_t frame = 0; frame < options.frames; ++frame) {
        SoakAction action = SoakAction::None;
        if (frame < tourFrames) {
            if (frame % options.tourFramesPerConfiguration == 0) {
                const TourStop& next = tour[frame / options.tourFramesPerConfiguration];
                screen.waitIdle();
                settings.post = withSwitchedPost(settings.post, next.post);
                settings.ps11Lighting = next.lighting;
                present(next.tier);
            }
        } else if (!pausedFrames && !minimisedFrames) {
            action = player.nextFrame();
        }
        if (action == SoakAction::Pause) {
            pausedFrames = player.pauseFrames();
            ++result.pauses;
        } else if (action == SoakAction::Resize) {
            screen.resize(player.windowSize());
            ++result.resizes;
        } else if (action == SoakAction::Minimise) {
            minimisedFrames = player.minimisedFrames();
            screen.setMinimised(true);
            ++result.minimises;
        } else if (action != SoakAction::None) {
            screen.waitIdle(); // as the windowed game does before a new presentation
            if (action == SoakAction::SwitchTier) {
                ++result.tierSwitches;
                present(switchable[player.pick(static_cast<uint32_t>(switchable.size()))]);
            } else {
                if (action == SoakAction::SwitchPost) {
                    ++result.postSwitches;
                    std::vector<std::string> switched;
                    for (const auto& choice : settings.post)
                        if (choice.argument.empty()) switched.push_back(choice.name);
                    settings.post = withSwitchedPost(settings.post, render::stepSwitchedPostEffects(switched, +1));
                } else {
                    ++result.lightingSwitches;
                    settings.ps11Lighting = settings.ps11Lighting == render::Ps11Lighting::SinglePass ? render::Ps11Lighting::Multipass
                                                                                                   : render::Ps11Lighting::SinglePass;
                }
                present(std::string(tiers::tierName(settings.tier)));
            }
        }
        uint32_t steps = 0;
        if (minimisedFrames) {
            // The game waits for the window to come back: no steps, nothing drawn.
        } else if (pausedFrames) {
            --pausedFrames;
        } else {
            for (; steps < options.stepsPerFrame; ++steps) session->step(player.nextStep());
            result.steps += steps;
        }
        session->prepareFrame(1.0f, static_cast<float>(steps) * kStepSeconds, pausedFrames ? &menu : nullptr);
        screen.show(session->renderer());
        if (minimisedFrames && --minimisedFrames == 0) screen.setMinimised(false);
        ++result.frames;

        if (frame % kFramesPerPoolSample == 0) {
            screen.waitIdle();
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
            restart();
            deathsBefore = 0;
        } else {
            deathsBefore = world.deaths();
        }
        if (frame + 1 == warmup) result.warm = sampleAtBaseline();
        if (options.seriesSamples && (frame + 1) % std::max<uint64_t>(1, options.frames / options.seriesSamples) == 0) {
            result.series.push_back(sampleNow());
        }
    }
    result.stateHash = session->world().stateHash(); // the last session as played, before the sample's fresh one
    result.end = sampleAtBaseline();
    if (warmup >= options.frames) result.warm = result.end; // no frame after the warm-up: nothing to compare
    result.particleCapacity = session->effects().particleCapacity();
    result.swapchainRecreations = screen.swapchainRecreations();
    result.framesNotDrawn = screen.framesNotDrawn();
    return result;
}

void writeSoakSummary(const std::filesystem::path& file, const SoakResult& result, bool validation, int validationMessages) {
    nlohmann::json summary;
    summary["frames"] = result.frames;
    summary["steps"] = result.steps;
    summary["restarts"] = result.restarts;
    summary["deaths"] = result.deaths;
    summary["completions"] = result.completions;
    summary["pauses"] = result.pauses;
    summary["tour_configurations"] = result.tourConfigurations;
    summary["switches"] = {{"tier", result.tierSwitches}, {"post", result.postSwitches}, {"ps11_lighting", result.lightingSwitches}};
    summary["warm"] = sampleJson(result.warm);
    summary["end"] = sampleJson(result.end);
    nlohmann::json series = nlohmann::json::array();
    for (const SoakSample& s : result.series) series.push_back(sampleJson(s));
    summary["series"] = series;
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
    if (result.windowed)
        summary["window"] = {{"resizes", result.resizes}, {"minimises", result.minimises},
                             {"swapchain_recreations", result.swapchainRecreations}, {"frames_not_drawn", result.framesNotDrawn}};
    summary["validation"] = validation;
    summary["seed"] = result.seed;
    summary["validation_messages"] = validationMessages;
    writeJsonFile(file, summary);
}

} // namespace sw::game
