#pragma once
// A level by id: assets/levels/<id>.gltf when it exists (the shipped levels), else the
// built-in test level; plus what the renderer and camera need from it.
#include "level/level_file.hpp"
#include "sim/weapon_table.hpp"

#include <optional>
#include <string>

namespace sw::game {

struct PlayableLevel {
    Level level;
    std::optional<scene::Scene> scene; // the glTF's geometry, materials and lights; none for the test level
    std::vector<CameraZone> cameraZones;
    std::filesystem::path file; // the level's glTF; empty for the built-in test level
};

// Throws LevelFileError or std::runtime_error naming the level and the problem.
PlayableLevel loadPlayableLevel(const std::string& id);

WeaponTable loadShippedWeapons();

// The level the game starts with and its bundled demo.
inline constexpr const char* kDefaultLevelId = "prison_ship";
std::filesystem::path bundledDemo();

} // namespace sw::game
