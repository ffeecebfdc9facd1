#include "auto_front.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>

namespace sw::game {

std::string describe(const Configuration& configuration) {
    std::string text(tiers::tierName(configuration.tier));
    if (configuration.tier == tiers::Tier::PS11) text += std::string(" ") + render::ps11LightingName(configuration.ps11Lighting);
    if (configuration.renderScale < 1.0f) {
        char scale[16];
        std::snprintf(scale, sizeof scale, " @%.2g", double(configuration.renderScale));
        text += scale;
    }
    return text;
}

void applyConfiguration(const Configuration& configuration, render::RenderSettings& settings) {
    settings.tier = configuration.tier;
    settings.ps11Lighting = configuration.ps11Lighting;
    settings.renderScale = configuration.renderScale;
}

std::vector<Configuration> autoCandidates(tiers::Tier highest, std::optional<render::Ps11Lighting> lighting,
                                          std::optional<float> scale) {
    std::vector<Configuration> candidates;
    std::vector<float> scales(std::begin(kAutoRenderScales), std::end(kAutoRenderScales));
    if (scale) scales = {*scale};
    for (int t = static_cast<int>(highest); t >= 0; --t) {
        const auto tier = static_cast<tiers::Tier>(t);
        std::vector<render::Ps11Lighting> lightings{render::Ps11Lighting::SinglePass};
        if (tier == tiers::Tier::PS11)
            lightings = lighting ? std::vector{*lighting}
                                 : std::vector{render::Ps11Lighting::SinglePass, render::Ps11Lighting::Multipass};
        for (const float s : scales)
            for (const render::Ps11Lighting l : lightings) candidates.push_back({tier, l, s});
    }
    return candidates;
}

void markDominated(std::vector<FrontEntry>& entries) {
    for (FrontEntry& entry : entries) {
        entry.dominated = false;
        for (const FrontEntry& other : entries)
            if (&other != &entry && other.ms <= entry.ms && other.error <= entry.error &&
                (other.ms < entry.ms || other.error < entry.error))
                entry.dominated = true;
    }
}

size_t chooseFromFront(const std::vector<FrontEntry>& entries, double budgetMs) {
    std::optional<size_t> best, fastest;
    for (size_t i = 0; i < entries.size(); ++i) {
        const FrontEntry& entry = entries[i];
        if (!fastest || entry.ms < entries[*fastest].ms) fastest = i;
        if (entry.dominated || entry.ms > budgetMs) continue;
        if (!best || entry.error < entries[*best].error) best = i;
    }
    return best ? *best : fastest.value_or(0);
}

namespace {

nlohmann::json entryJson(const FrontEntry& entry) {
    const auto rounded = [](double value, double perUnit) { return std::round(value * perUnit) / perUnit; };
    return {{"tier", std::string(tiers::tierName(entry.configuration.tier))},
            {"ps11_lighting", render::ps11LightingName(entry.configuration.ps11Lighting)},
            {"render_scale", rounded(double(entry.configuration.renderScale), 1e3)},
            {"ms", rounded(entry.ms, 1e3)},
            {"error", rounded(entry.error, 1e6)},
            {"dominated", entry.dominated}};
}

} // namespace

nlohmann::json frontJson(const AutoFront& front) {
    nlohmann::json entries = nlohmann::json::array();
    for (const FrontEntry& entry : front.entries) entries.push_back(entryJson(entry));
    nlohmann::json result{{"front", entries}, {"cached", front.fromCache}, {"cache_file", front.cacheFile}};
    if (front.chosen < front.entries.size()) result["chosen"] = entryJson(front.entries[front.chosen]);
    return result;
}

void printFront(const AutoFront& front, double budgetMs) {
    std::printf("auto: the measured front (GPU ms per frame, FLIP against ps3.0 at scale 1), budget %.2f ms%s\n", budgetMs,
                front.fromCache ? (", read from " + front.cacheFile).c_str() : "");
    for (size_t i = 0; i < front.entries.size(); ++i) {
        const FrontEntry& entry = front.entries[i];
        std::printf("auto:   %-22s %8.2f ms  error %.4f%s%s\n", describe(entry.configuration).c_str(), entry.ms, entry.error,
                    entry.dominated ? "  dominated" : "", i == front.chosen ? "  <- chosen" : "");
    }
}

} // namespace sw::game
