#include "game_assets.hpp"

#include "cli/auto_front_cache.hpp"

namespace sw::game {

std::shared_ptr<const GameAssets> loadGameAssets(const std::string& levelId) {
    auto assets = std::make_shared<GameAssets>(GameAssets{loadPlayableLevel(levelId), loadShippedWeapons(), loadCharacterRigs(), ""});
    const PlayableLevel& playable = assets->playable;
    assets->sceneKey = "level " + playable.level.id + " " + (playable.file.empty() ? "built-in" : sceneFingerprint(playable.file));
    return assets;
}

} // namespace sw::game
