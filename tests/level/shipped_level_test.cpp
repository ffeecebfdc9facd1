// The shipped level, assets/levels/prison_ship.gltf: it loads, and it holds what the
// game design asks for (docs/level-format.md, shared spec game.md).
#include "level_test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

namespace sw::game::test {
namespace {

TEST(ShippedLevel, LoadsWithIdFromTheFileName) {
    const LoadedLevel& loaded = shippedLevel();
    EXPECT_EQ(loaded.level.id, "prison_ship");
    EXPECT_FALSE(loaded.scene.meshes.empty());
    EXPECT_GE(loaded.level.solids.size(), 20u);
}

TEST(ShippedLevel, HasSpawnExitAndCheckpointsAboveTheKillPlane) {
    const Level& level = shippedLevel().level;
    EXPECT_GT(level.playerSpawn.y, level.killPlaneY);
    EXPECT_GT(level.exit.max.x - level.exit.min.x, 0.5f);
    ASSERT_GE(level.checkpoints.size(), 2u);
    for (const Checkpoint& checkpoint : level.checkpoints) EXPECT_GT(checkpoint.respawnFeet.y, level.killPlaneY);
    // The spawn and the exit are far apart: the level is more than one room.
    EXPECT_GT(std::abs(level.exit.center().x - level.playerSpawn.x), 30.0f);
}

TEST(ShippedLevel, HasAtLeastThreeEnemiesWithPatrolsAroundThem) {
    const Level& level = shippedLevel().level;
    ASSERT_GE(level.enemies.size(), 3u);
    for (const EnemySpawn& enemy : level.enemies) {
        EXPECT_LE(enemy.patrolMinX, enemy.feet.x);
        EXPECT_GE(enemy.patrolMaxX, enemy.feet.x);
        EXPECT_GT(enemy.dropAmmo, 0);
    }
}

TEST(ShippedLevel, EveryWeaponIsObtainable) {
    // The pistol is carried from the start; the others come from weapon pickups or
    // from guards, who drop their weapon on death (a pistol guard drops ammo).
    const Level& level = shippedLevel().level;
    std::set<WeaponId> obtainable{WeaponId::Pistol};
    for (const EnemySpawn& enemy : level.enemies) obtainable.insert(enemy.weapon);
    for (const PickupSpawn& pickup : level.pickups)
        if (pickup.kind == PickupKind::Weapon) obtainable.insert(pickup.weapon);
    EXPECT_EQ(obtainable.size(), static_cast<std::size_t>(kWeaponCount));
}

TEST(ShippedLevel, HasOneWayBalconiesCoverAndEmitters) {
    const LoadedLevel& loaded = shippedLevel();
    EXPECT_TRUE(std::any_of(loaded.level.solids.begin(), loaded.level.solids.end(), [](const Solid& s) { return s.oneWay; }));
    EXPECT_FALSE(loaded.level.coverPoints.empty());
    ASSERT_FALSE(loaded.emitters.empty());
    EXPECT_TRUE(std::any_of(loaded.emitters.begin(), loaded.emitters.end(), [](const ParticleEmitter& e) { return e.effect == "fire"; }));
}

TEST(ShippedLevel, EveryRoomHasACameraZoneAndTheSpawnIsInOne) {
    const LoadedLevel& loaded = shippedLevel();
    EXPECT_GE(loaded.cameraZones.size(), 4u);
    const CameraZone* zone = cameraZoneAt(loaded.cameraZones, loaded.level.playerSpawn + glm::vec2(0.0f, 1.0f));
    ASSERT_NE(zone, nullptr);
    EXPECT_EQ(zone->name, "camera_zone_cell_block");
    EXPECT_EQ(cameraZoneAt(loaded.cameraZones, {-500.0f, -500.0f}), nullptr);
}

TEST(ShippedLevel, HasPointLightsAndOneDirectionalLight) {
    const scene::Scene& scene = shippedLevel().scene;
    const auto count = [&](scene::LightType type) {
        return std::count_if(scene.lights.begin(), scene.lights.end(), [&](const scene::Light& l) { return l.type == type; });
    };
    EXPECT_EQ(count(scene::LightType::Directional), 1);
    EXPECT_GE(count(scene::LightType::Point), 3);
}

TEST(ShippedLevel, MaterialsCarryTexturesAndSpecularExtras) {
    const scene::Scene& scene = shippedLevel().scene;
    bool normalMapped = false, selfLit = false, customSpecular = false;
    for (const scene::Material& material : scene.materials) {
        normalMapped = normalMapped || material.normalTexture >= 0;
        selfLit = selfLit || material.emissiveTexture >= 0;
        customSpecular = customSpecular || material.shininess == 64.0f; // the red balconies' extras
    }
    EXPECT_TRUE(normalMapped);
    EXPECT_TRUE(selfLit);
    EXPECT_TRUE(customSpecular);
}

TEST(ShippedLevel, StaysSmallForTheCpuRasteriser) {
    std::size_t triangles = 0;
    for (const scene::Mesh& mesh : shippedLevel().scene.meshes)
        for (const scene::Primitive& primitive : mesh.primitives) triangles += primitive.indices.size() / 3;
    EXPECT_LT(triangles, 5000u);
    EXPECT_LT(std::filesystem::file_size(kShippedLevel), 2u * 1024u * 1024u);
}

TEST(CameraZoneAt, PrefersTheSmallestContainingZone) {
    const std::vector<CameraZone> zones = {{"hall", {{0, 0}, {20, 10}}, 1.0f}, {"closet", {{2, 2}, {4, 4}}, 1.5f}};
    EXPECT_EQ(cameraZoneAt(zones, {3, 3})->name, "closet");
    EXPECT_EQ(cameraZoneAt(zones, {10, 3})->name, "hall");
}

} // namespace
} // namespace sw::game::test
