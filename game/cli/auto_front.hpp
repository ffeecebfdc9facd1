#pragma once
// The auto tier's choice, from measurements: each candidate configuration (a tier, how
// ps1.1 lights, a render scale) with its GPU time per frame and its error against ps3.0
// at scale 1. A configuration another beats on both is dominated; auto takes the
// lowest-error one within the budget, else the fastest.
#include "render_settings.hpp"

#include "sw/tiers/tier.hpp"

#include <nlohmann/json_fwd.hpp>

#include <optional>
#include <string>
#include <vector>

namespace sw::game {

struct Configuration {
    tiers::Tier tier = tiers::Tier::PS30;
    render::Ps11Lighting ps11Lighting = render::Ps11Lighting::SinglePass; // ps1.1 only
    float renderScale = 1.0f;
    bool operator==(const Configuration&) const = default;
};

// "ps1.1 multipass @0.75": the tier, ps1.1's lighting, the scale below 1.
std::string describe(const Configuration& configuration);
void applyConfiguration(const Configuration& configuration, render::RenderSettings& settings);

// The render scales auto tries at each tier.
inline constexpr float kAutoRenderScales[] = {1.0f, 0.75f, 0.5f};

// Every tier up to `highest`, ps1.1 in each of its lightings, at each scale; an axis the
// command line fixed (`lighting`, `scale`) keeps its one value. The reference (ps3.0 at
// scale 1, against which errors are taken) comes first when `highest` allows it.
std::vector<Configuration> autoCandidates(tiers::Tier highest, std::optional<render::Ps11Lighting> lighting,
                                          std::optional<float> scale);

struct FrontEntry {
    Configuration configuration;
    double ms = 0.0;    // median GPU time per frame
    double error = 0.0; // FLIP mean against ps3.0 at scale 1 (perceptual_error.hpp)
    bool dominated = false;
};

// An entry as the summary and the cache write it ({tier, ps11_lighting, render_scale, ms,
// error, dominated}), and back: nothing for an entry of the wrong shape or out of range,
// with `problem` saying what.
nlohmann::json entryJson(const FrontEntry& entry);
std::optional<FrontEntry> entryFromJson(const nlohmann::json& json, std::string& problem);

// Marks each entry another beats: no slower and no worse, and better in one.
void markDominated(std::vector<FrontEntry>& entries);

// The lowest-error entry that is not dominated and fits `budgetMs`, else the fastest of
// those not dominated.
size_t chooseFromFront(const std::vector<FrontEntry>& entries, double budgetMs);

struct AutoFront {
    std::vector<FrontEntry> entries;
    size_t chosen = 0;
    bool fromCache = false;
    std::string cacheFile; // where it was read or written; empty when not cached
};

// The summary's "auto": {"front": [{tier, ps11_lighting, render_scale, ms, error, dominated}...],
// "chosen": {...}, "cached": bool, "cache_file": path}.
nlohmann::json frontJson(const AutoFront& front);
// Prints the front as a table, one line per entry, the chosen one marked.
void printFront(const AutoFront& front, double budgetMs);

} // namespace sw::game
