#include "post_effect_options.hpp"

#include <cstdio>

namespace sw::game {

void addPostEffectOptions(CLI::App& command, PostEffectFlags& flags) {
    for (const render::PostEffectKind& kind : render::postEffectKinds()) {
        const std::string name(kind.name);
        if (kind.argument.empty()) command.add_flag("--" + name, flags.on[name], std::string(kind.help));
        else command.add_option("--" + name, flags.argument[name], std::string(kind.help))->type_name(std::string(kind.argument));
    }
}

std::vector<render::PostEffectChoice> chosenPostEffects(const PostEffectFlags& flags) {
    std::vector<render::PostEffectChoice> chosen;
    for (const render::PostEffectKind& kind : render::postEffectKinds()) {
        const std::string name(kind.name);
        if (const auto on = flags.on.find(name); on != flags.on.end() && on->second) chosen.push_back({name, ""});
        if (const auto given = flags.argument.find(name); given != flags.argument.end() && !given->second.empty())
            chosen.push_back({name, given->second});
    }
    return chosen;
}

void noteUnavailablePostEffects(const std::vector<render::PostEffectChoice>& post, tiers::Tier tier) {
    for (const render::PostEffectChoice& choice : post) {
        const render::PostEffectKind* kind = render::findPostEffect(choice.name);
        if (kind && !kind->availableAt(tier))
            std::printf("note: %s has no %s; rendering without it\n", std::string(tiers::tierName(tier)).c_str(),
                        choice.name.c_str());
    }
}

} // namespace sw::game
