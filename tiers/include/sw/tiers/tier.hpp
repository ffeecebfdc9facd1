#pragma once
// The three capability tiers, named after the Direct3D 9 pixel shader models of the
// course article. A tier is a pair (pixel model, vertex model): ps2.0 <-> vs2.0.
#include <array>
#include <optional>
#include <string_view>

namespace sw::tiers {

enum class Tier { PS11, PS20, PS30 };

// The shader stage, as the analyzer sees it. Compute has no Direct3D 9 model: it is
// parsed and counted, but no budget applies (docs/tiers.md).
enum class Stage { Vertex, Fragment, Compute };

inline constexpr std::array kAllTiers{Tier::PS11, Tier::PS20, Tier::PS30};

std::string_view tierName(Tier tier); // "ps1.1", "ps2.0", "ps3.0"
// Accepts a tier name or the matching vertex model name ("vs2.0" is tier ps2.0).
std::optional<Tier> parseTier(std::string_view text);

std::string_view stageName(Stage stage); // "vert", "frag", "comp"
std::optional<Stage> parseStage(std::string_view text);

// The Direct3D 9 model a stage is held to under a tier: "ps2.0", "vs2.0"; "cs" for compute.
std::string_view modelName(Tier tier, Stage stage);

} // namespace sw::tiers
