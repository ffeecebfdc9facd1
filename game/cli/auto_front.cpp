#include "auto_front.hpp"

#include "json_file.hpp"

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
        if (entry.dominated) continue;
        if (!fastest || entry.ms < entries[*fastest].ms) fastest = i;
        if (entry.ms <= budgetMs && (!best || entry.error < entries[*best].error)) best = i;
    }
    return best ? *best : fastest.value_or(0);
}

// The figures at full precision: a reader that checks the dominance again must see what
// decided it. The scale as the summary gives it.
nlohmann::json entryJson(const FrontEntry& entry) {
    return {{"tier", std::string(tiers::tierName(entry.configuration.tier))},
            {"ps11_lighting", render::ps11LightingName(entry.configuration.ps11Lighting)},
            {"render_scale", settingForJson(entry.configuration.renderScale)},
            {"ms", entry.ms},
            {"error", entry.error},
            {"dominated", entry.dominated}};
}

std::optional<FrontEntry> entryFromJson(const nlohmann::json& json, std::string& problem) {
    if (!json.is_object()) return problem = "an entry is not an object", std::nullopt;
    // Read by type: a field of another type is a bad entry, never an exception.
    const auto text = [&](const char* key) {
        const auto it = json.find(key);
        return it != json.end() && it->is_string() ? it->get<std::string>() : std::string();
    };
    const auto number = [&](const char* key) {
        const auto it = json.find(key);
        return it != json.end() && it->is_number() ? it->get<double>() : std::nan("");
    };
    const auto tier = tiers::parseTier(text("tier"));
    const auto lighting = render::ps11LightingNamed(text("ps11_lighting"));
    const double scale = number("render_scale"), ms = number("ms"), error = number("error");
    if (!tier) return problem = "an entry's tier is not ps1.1, ps2.0 or ps3.0", std::nullopt;
    if (!lighting) return problem = "an entry's ps11_lighting is not single or multipass", std::nullopt;
    if (!(scale >= 0.5 && scale <= 1.0)) return problem = "an entry's render_scale is not 0.5 to 1", std::nullopt;
    if (!(std::isfinite(ms) && ms > 0.0)) return problem = "an entry's ms is not a positive number", std::nullopt;
    if (!(error >= 0.0 && error <= 1.0)) return problem = "an entry's error is not 0 to 1", std::nullopt;
    return FrontEntry{{*tier, *lighting, static_cast<float>(scale)}, ms, error, false};
}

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
