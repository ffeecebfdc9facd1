#pragma once
// A command-line flag for every post effect the renderer has (post_effect.hpp's table):
// --NAME, or --NAME FILE for an effect that takes one. Shared by every command that renders.
#include "post_effect.hpp"

#include "sw/tiers/tier.hpp"

#include <CLI/CLI.hpp>

#include <map>
#include <string>
#include <vector>

namespace sw::game {

struct PostEffectFlags {
    std::map<std::string, bool, std::less<>> on;
    std::map<std::string, std::string, std::less<>> argument;
};

void addPostEffectOptions(CLI::App& command, PostEffectFlags& flags);
// What the flags ask for, in the table's order.
std::vector<render::PostEffectChoice> chosenPostEffects(const PostEffectFlags& flags);
// Prints a note for each effect asked for that `tier` does not have (it is left out).
void noteUnavailablePostEffects(const std::vector<render::PostEffectChoice>& post, tiers::Tier tier);

} // namespace sw::game
