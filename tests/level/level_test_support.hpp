#pragma once
// Shared by the level tests: the shipped files, and small glTF documents written on the fly.
#include "level/level_file.hpp"
#include "sim/weapon_table.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <unistd.h>
#include <fstream>
#include <string>

namespace sw::game::test {

inline const std::string kShippedLevel = SW_PRISON_SHIP_GLTF;
inline const std::string kShippedDemo = SW_PRISON_SHIP_DEMO;

inline const LoadedLevel& shippedLevel() {
    static const LoadedLevel level = loadLevel(kShippedLevel);
    return level;
}

inline const WeaponTable& shippedWeapons() {
    static const WeaponTable table = loadWeaponTable(SW_WEAPONS_JSON);
    return table;
}

// A node of a minimal level document: name, translation, optional scale, extras.
inline nlohmann::json levelNode(const std::string& name, glm::vec2 at, nlohmann::json extras,
                                glm::vec2 halfSize = {0.0f, 0.0f}) {
    nlohmann::json node = {{"name", name}, {"translation", {at.x, at.y, 0.0}}, {"extras", std::move(extras)}};
    if (halfSize.x > 0.0f) node["scale"] = {halfSize.x, halfSize.y, 1.0};
    return node;
}

// The smallest valid level: a floor, a spawn, an exit. Tests break one thing in it.
inline nlohmann::json minimalLevelNodes() {
    return nlohmann::json::array({
        levelNode("floor", {0.0f, -0.5f}, {{"collision", "solid"}}, {20.0f, 0.5f}),
        levelNode("spawn", {0.0f, 0.0f}, {{"entity", "player_spawn"}}),
        levelNode("exit", {15.0f, 1.0f}, {{"entity", "exit"}}, {1.0f, 1.0f}),
    });
}

inline nlohmann::json gltfWithNodes(const nlohmann::json& nodes) {
    nlohmann::json scene = {{"nodes", nlohmann::json::array()}};
    for (std::size_t i = 0; i < nodes.size(); ++i) scene["nodes"].push_back(i);
    return {{"asset", {{"version", "2.0"}}}, {"scene", 0}, {"scenes", {scene}}, {"nodes", nodes}};
}

// A scratch directory per test process, emptied on first use: ctest runs the discovered
// tests as separate processes in parallel, so one shared folder would be removed under another.
inline std::filesystem::path scratchDirectory() {
    static const std::filesystem::path directory = [] {
        const auto path = std::filesystem::temp_directory_path() / ("sw_level_tests_" + std::to_string(::getpid()));
        std::filesystem::remove_all(path);
        std::filesystem::create_directories(path);
        return path;
    }();
    return directory;
}

inline std::string writeText(const std::string& fileName, const std::string& text) {
    const std::filesystem::path path = scratchDirectory() / fileName;
    std::ofstream(path, std::ios::binary) << text;
    return path.string();
}

} // namespace sw::game::test
