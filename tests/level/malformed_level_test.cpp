// Level files with one thing wrong, written by the test: each gives a LevelFileError
// that names the file, the node and the problem, never a crash or a silent default.
#include "level_test_support.hpp"

#include <gtest/gtest.h>

namespace sw::game::test {
namespace {

// Loads the nodes as a level file; returns the error message ("" when it loads).
std::string loadError(const std::string& fileName, const nlohmann::json& nodes) {
    const std::string path = writeText(fileName, gltfWithNodes(nodes).dump(1));
    try {
        loadLevel(path);
    } catch (const LevelFileError& error) {
        return error.what();
    }
    return "";
}

nlohmann::json withNode(nlohmann::json node) {
    nlohmann::json nodes = minimalLevelNodes();
    nodes.push_back(std::move(node));
    return nodes;
}

nlohmann::json guard(nlohmann::json extras) { return levelNode("guard_a", {5.0f, 0.0f}, std::move(extras)); }

nlohmann::json goodGuardExtras() {
    return {{"entity", "enemy"}, {"weapon", "shotgun"}, {"patrol", {-2.0, 2.0}}, {"drop_ammo", 6}};
}

TEST(MalformedLevel, TheMinimalLevelLoads) {
    // The baseline every other test breaks: if this fails, the others prove nothing.
    EXPECT_EQ(loadError("minimal.gltf", withNode(guard(goodGuardExtras()))), "");
    const LoadedLevel loaded = loadLevel((scratchDirectory() / "minimal.gltf").string());
    ASSERT_EQ(loaded.level.enemies.size(), 1u);
    EXPECT_EQ(loaded.level.enemies[0].weapon, WeaponId::Shotgun);
    EXPECT_FLOAT_EQ(loaded.level.enemies[0].patrolMinX, 3.0f);
    EXPECT_FLOAT_EQ(loaded.level.enemies[0].patrolMaxX, 7.0f);
    EXPECT_FLOAT_EQ(loaded.level.exit.min.x, 14.0f);
    EXPECT_FLOAT_EQ(loaded.level.exit.max.y, 2.0f);
    EXPECT_EQ(loaded.level.id, "minimal");
}

TEST(MalformedLevel, MissingSpawn) {
    nlohmann::json nodes = minimalLevelNodes();
    nodes.erase(1);
    const std::string message = loadError("no_spawn.gltf", nodes);
    EXPECT_NE(message.find("no_spawn.gltf: no player_spawn"), std::string::npos) << message;
}

TEST(MalformedLevel, MissingExit) {
    nlohmann::json nodes = minimalLevelNodes();
    nodes.erase(2);
    const std::string message = loadError("no_exit.gltf", nodes);
    EXPECT_NE(message.find("no_exit.gltf: no exit"), std::string::npos) << message;
}

TEST(MalformedLevel, TwoSpawns) {
    const std::string message = loadError("two_spawns.gltf", withNode(levelNode("spawn_b", {1, 0}, {{"entity", "player_spawn"}})));
    EXPECT_NE(message.find("more than one player_spawn"), std::string::npos) << message;
}

TEST(MalformedLevel, UnknownEntityKind) {
    const std::string message = loadError("bad_entity.gltf", withNode(levelNode("beast", {3, 0}, {{"entity", "dragon"}})));
    EXPECT_NE(message.find("bad_entity.gltf: node 'beast' (nodes[3]): unknown entity 'dragon'"), std::string::npos) << message;
}

TEST(MalformedLevel, UnknownWeapon) {
    nlohmann::json extras = goodGuardExtras();
    extras["weapon"] = "laser";
    const std::string message = loadError("bad_weapon.gltf", withNode(guard(extras)));
    EXPECT_NE(message.find("node 'guard_a'"), std::string::npos) << message;
    EXPECT_NE(message.find("weapon 'laser' is not one of pistol, shotgun, smg, rifle"), std::string::npos) << message;
}

TEST(MalformedLevel, MissingField) {
    nlohmann::json extras = goodGuardExtras();
    extras.erase("drop_ammo");
    const std::string message = loadError("missing_field.gltf", withNode(guard(extras)));
    EXPECT_NE(message.find("node 'guard_a' (nodes[3]): missing 'drop_ammo'"), std::string::npos) << message;
}

TEST(MalformedLevel, MisspeltKeyIsAnErrorNotADefault) {
    nlohmann::json extras = goodGuardExtras();
    extras["drop_amo"] = 3;
    const std::string message = loadError("misspelt.gltf", withNode(guard(extras)));
    EXPECT_NE(message.find("unknown key 'drop_amo'"), std::string::npos) << message;
}

TEST(MalformedLevel, WrongTypes) {
    nlohmann::json extras = goodGuardExtras();
    extras["patrol"] = {5.0, -5.0};
    EXPECT_NE(loadError("bad_patrol.gltf", withNode(guard(extras))).find("'patrol' must be [from, to] with from <= to"), std::string::npos);
    extras = goodGuardExtras();
    extras["drop_ammo"] = 2.5;
    EXPECT_NE(loadError("bad_drop.gltf", withNode(guard(extras))).find("'drop_ammo' must be a whole number"), std::string::npos);
    const std::string zone = loadError("bad_zoom.gltf", withNode(levelNode("zone", {0, 0}, {{"entity", "camera_zone"}, {"zoom", "close"}}, {5, 5})));
    EXPECT_NE(zone.find("'zoom' must be a number, got string"), std::string::npos) << zone;
}

TEST(MalformedLevel, UnknownCollisionKindAndFlatBox) {
    EXPECT_NE(loadError("bad_collision.gltf", withNode(levelNode("ledge", {0, 3}, {{"collision", "ladder"}}, {1, 1})))
                  .find("collision 'ladder' is not one of solid, one_way"),
              std::string::npos);
    nlohmann::json flat = levelNode("sheet", {0, 3}, {{"collision", "solid"}}, {1, 1});
    flat["scale"] = {1.0, 0.0, 1.0};
    EXPECT_NE(loadError("flat_box.gltf", withNode(flat)).find("node 'sheet' (nodes[3]): its box is empty"), std::string::npos);
}

// A light node as Blender re-exports it: the light without its range, the range in extras.
nlohmann::json withLight(const nlohmann::json& lightExtras, double lightRange) {
    nlohmann::json nodes = minimalLevelNodes();
    nodes.push_back({{"name", "lamp"}, {"translation", {2.0, 3.0, 1.0}}, {"extras", lightExtras},
                     {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
    nlohmann::json light = {{"type", "point"}, {"intensity", 40.0}};
    if (lightRange > 0.0) light["range"] = lightRange;
    nlohmann::json gltf = gltfWithNodes(nodes);
    gltf["extensionsUsed"] = {"KHR_lights_punctual"};
    gltf["extensions"] = {{"KHR_lights_punctual", {{"lights", {light}}}}};
    return gltf;
}

std::string lightError(const std::string& fileName, const nlohmann::json& gltf, float* range = nullptr) {
    const std::string path = writeText(fileName, gltf.dump(1));
    try {
        const LoadedLevel loaded = loadLevel(path);
        if (range) *range = loaded.scene.lights.at(0).range;
    } catch (const LevelFileError& error) {
        return error.what();
    }
    return "";
}

TEST(MalformedLevel, ALightWithoutRangeTakesItsNodesLightRange) {
    float range = 0.0f;
    EXPECT_EQ(lightError("range_restored.gltf", withLight({{"light_range", 14.0}}, 0.0), &range), "");
    EXPECT_FLOAT_EQ(range, 14.0f);
    EXPECT_EQ(lightError("range_agrees.gltf", withLight({{"light_range", 14.0}}, 14.0), &range), "");
    const std::string disagree = lightError("range_disagrees.gltf", withLight({{"light_range", 9.0}}, 14.0));
    EXPECT_NE(disagree.find("node 'lamp'"), std::string::npos) << disagree;
    EXPECT_NE(disagree.find("disagrees with its light's range"), std::string::npos) << disagree;
    EXPECT_NE(lightError("range_negative.gltf", withLight({{"light_range", -1.0}}, 0.0)).find("light_range must be positive"),
              std::string::npos);
    EXPECT_NE(lightError("range_typo.gltf", withLight({{"light_rnage", 14.0}, {"light_range", 14.0}}, 0.0)).find("light_rnage"),
              std::string::npos)
        << "an unknown key beside light_range is an error";
}

TEST(MalformedLevel, ExtrasThatAreNotAnObject) {
    nlohmann::json node = levelNode("odd", {0, 0}, "entity=enemy");
    const std::string message = loadError("extras_string.gltf", withNode(node));
    EXPECT_NE(message.find("node 'odd' (nodes[3]): extras must be a JSON object, got string"), std::string::npos) << message;
}

TEST(MalformedLevel, BrokenJsonNamesTheFile) {
    std::string text = gltfWithNodes(withNode(guard(goodGuardExtras()))).dump(1);
    text.resize(text.find("drop_ammo") + 12); // cut inside the guard's extras
    const std::string path = writeText("broken_json.gltf", text);
    try {
        loadLevel(path);
        FAIL() << "a truncated file loaded";
    } catch (const LevelFileError& error) {
        EXPECT_NE(std::string(error.what()).find("broken_json.gltf"), std::string::npos) << error.what();
    }
}

TEST(MalformedLevel, MissingFileNamesTheFile) {
    try {
        loadLevel("/nonexistent/level.gltf");
        FAIL() << "a missing file loaded";
    } catch (const LevelFileError& error) {
        EXPECT_NE(std::string(error.what()).find("/nonexistent/level.gltf"), std::string::npos) << error.what();
    }
}

TEST(MalformedLevel, DuplicateNamesAreRejected) {
    // Lists are ordered by node name (Blender may reorder nodes on export), so names must be unique.
    const std::string message = loadError("duplicate.gltf", withNode(levelNode("floor", {0, 5}, {{"collision", "one_way"}}, {1, 0.1f})));
    EXPECT_NE(message.find("the name is also used by nodes[0]"), std::string::npos) << message;
}

TEST(LevelOrder, ListsFollowNodeNamesNotFileOrder) {
    nlohmann::json nodes = minimalLevelNodes();
    nlohmann::json extras = goodGuardExtras();
    nodes.push_back(levelNode("guard_b", {9.0f, 0.0f}, extras));
    nodes.push_back(levelNode("guard_a", {5.0f, 0.0f}, extras));
    const LoadedLevel loaded = loadLevel(writeText("order.gltf", gltfWithNodes(nodes).dump()));
    ASSERT_EQ(loaded.level.enemies.size(), 2u);
    EXPECT_FLOAT_EQ(loaded.level.enemies[0].feet.x, 5.0f);
    EXPECT_FLOAT_EQ(loaded.level.enemies[1].feet.x, 9.0f);
}

TEST(LevelTransforms, ParentsMoveTheirChildren) {
    // Entities are read from world positions, so grouping nodes under a room root works.
    nlohmann::json nodes = minimalLevelNodes();
    nodes.push_back({{"name", "room"}, {"translation", {100.0, 10.0, 0.0}}, {"children", {4}}});
    nodes.push_back(levelNode("guard_a", {5.0f, 0.0f}, goodGuardExtras()));
    nlohmann::json gltf = gltfWithNodes(nodes);
    gltf["scenes"][0]["nodes"] = {0, 1, 2, 3}; // node 4 is reached through its parent
    const LoadedLevel loaded = loadLevel(writeText("parented.gltf", gltf.dump()));
    ASSERT_EQ(loaded.level.enemies.size(), 1u);
    EXPECT_FLOAT_EQ(loaded.level.enemies[0].feet.x, 105.0f);
    EXPECT_FLOAT_EQ(loaded.level.enemies[0].feet.y, 10.0f);
}

} // namespace
} // namespace sw::game::test
