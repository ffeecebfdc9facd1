#pragma once
// What a game loads from files and never changes while it is played: the level (its glTF
// and extras), the weapon table, the characters' rigs, and the level's fingerprint for the
// auto tier's cache. Loaded once and shared by every session that plays the level, so a
// restart builds a new world from them instead of parsing the files again (the soak's
// restarts parsed them each time, and that churn fragmented the heap).
#include "character_presenter.hpp"
#include "playable_level.hpp"

#include <memory>
#include <string>

namespace sw::game {

struct GameAssets {
    PlayableLevel playable;
    WeaponTable weapons;
    CharacterRigs rigs;
    std::string sceneKey; // "level ID FINGERPRINT": what the auto tier's cache knows the level by
};

// Throws what the loaders throw, naming the file and the problem.
std::shared_ptr<const GameAssets> loadGameAssets(const std::string& levelId);

} // namespace sw::game
