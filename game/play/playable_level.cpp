#include "playable_level.hpp"

#include "shader_library.hpp"
#include "sim/test_level.hpp"

#include <stdexcept>

namespace sw::game {

PlayableLevel loadPlayableLevel(const std::string& id) {
    const std::filesystem::path file = render::sourceRoot() / "assets" / "levels" / (id + ".gltf");
    PlayableLevel playable;
    if (std::filesystem::exists(file)) {
        LoadedLevel loaded = loadLevel(file.string());
        playable.level = std::move(loaded.level);
        playable.scene = std::move(loaded.scene);
        playable.cameraZones = std::move(loaded.cameraZones);
        playable.file = file;
        return playable;
    }
    if (id == kTestLevelId) {
        playable.level = makeTestLevel();
        return playable;
    }
    throw std::runtime_error("no level '" + id + "': neither " + file.string() + " nor the built-in '" +
                             kTestLevelId + "'");
}

WeaponTable loadShippedWeapons() { return loadWeaponTable(render::sourceRoot() / "assets" / "data" / "weapons.json"); }

std::filesystem::path bundledDemo() {
    return render::sourceRoot() / "assets" / "demos" / (std::string(kDefaultLevelId) + ".replay");
}

} // namespace sw::game
