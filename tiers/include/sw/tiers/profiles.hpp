#pragma once
// The course article's hardware column as named profiles that clamp the highest tier
// (shared/spec/tiers.md, "Hardware profiles").
#include "sw/tiers/tier.hpp"

#include <optional>
#include <string_view>

namespace sw::tiers {

struct HardwareProfile {
    std::string_view name;
    std::string_view hardware;
    Tier highestTier;
};

// GeForce 4 / Radeon 8xxx: ps1.1; GeForce FX / Radeon 9xxx: ps2.0; GeForce 6 / Radeon X1xxx: ps3.0.
inline constexpr HardwareProfile kHardwareProfiles[] = {
    {"geforce4", "GeForce 4 / Radeon 8xxx", Tier::PS11},
    {"geforcefx", "GeForce FX / Radeon 9xxx", Tier::PS20},
    {"geforce6", "GeForce 6 / Radeon X1xxx", Tier::PS30},
};

inline std::optional<HardwareProfile> findProfile(std::string_view name) {
    for (const auto& profile : kHardwareProfiles)
        if (profile.name == name) return profile;
    return std::nullopt;
}

// The TIER value shaders see in their preprocessor blocks: 11, 20, 30.
inline int tierDefineValue(Tier tier) { return tier == Tier::PS11 ? 11 : tier == Tier::PS20 ? 20 : 30; }

} // namespace sw::tiers
