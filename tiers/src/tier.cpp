#include "sw/tiers/tier.hpp"

namespace sw::tiers {
namespace {

struct TierNames {
    Tier tier;
    std::string_view pixel;
    std::string_view vertex;
};

constexpr std::array<TierNames, 3> kTierNames{{
    {Tier::PS11, "ps1.1", "vs1.1"},
    {Tier::PS20, "ps2.0", "vs2.0"},
    {Tier::PS30, "ps3.0", "vs3.0"},
}};

const TierNames& namesOf(Tier tier) {
    for (const TierNames& names : kTierNames)
        if (names.tier == tier) return names;
    return kTierNames.front();
}

} // namespace

std::string_view tierName(Tier tier) { return namesOf(tier).pixel; }

std::optional<Tier> parseTier(std::string_view text) {
    for (const TierNames& names : kTierNames)
        if (text == names.pixel || text == names.vertex) return names.tier;
    return std::nullopt;
}

std::string_view stageName(Stage stage) {
    switch (stage) {
    case Stage::Vertex: return "vert";
    case Stage::Fragment: return "frag";
    case Stage::Compute: return "comp";
    }
    return "?";
}

std::optional<Stage> parseStage(std::string_view text) {
    for (Stage stage : {Stage::Vertex, Stage::Fragment, Stage::Compute})
        if (text == stageName(stage)) return stage;
    return std::nullopt;
}

std::string_view modelName(Tier tier, Stage stage) {
    switch (stage) {
    case Stage::Vertex: return namesOf(tier).vertex;
    case Stage::Fragment: return namesOf(tier).pixel;
    case Stage::Compute: return "cs";
    }
    return "?";
}

} // namespace sw::tiers
