// Ammo and weapon pickups, caps, and what dead guards drop.
#include "test_support.hpp"

#include <gtest/gtest.h>

namespace sw::game {
namespace {

using test::shippedWeapons;

// The player spawns at x = 0 and walks right over whatever the level holds.
World worldWithPickups(std::vector<PickupSpawn> pickups) {
    Level level = test::flatLevel();
    level.pickups = std::move(pickups);
    return World(level, shippedWeapons(), 1);
}

void walkRight(World& world, int steps) {
    for (int i = 0; i < steps; ++i) world.step(test::buttons({Button::Right}));
}

TEST(Pickups, AmmoGoesToTheReserveAndThePickupIsGone) {
    World world = worldWithPickups({{{2.0f, 0.5f}, PickupKind::Ammo, WeaponId::Pistol, 5}});
    const int before = world.player().arsenal.slot(WeaponId::Pistol).reserve;
    walkRight(world, 60);
    EXPECT_EQ(world.player().arsenal.slot(WeaponId::Pistol).reserve, before + 5);
    EXPECT_TRUE(world.pickups()[0].taken);
}

TEST(Pickups, AtTheAmmoCapTheRestStaysOnTheFloor) {
    const int cap = shippedWeapons()[WeaponId::Pistol].ammoCap;
    World world = worldWithPickups({{{2.0f, 0.5f}, PickupKind::Ammo, WeaponId::Pistol, cap}});
    const int before = world.player().arsenal.slot(WeaponId::Pistol).reserve;
    ASSERT_GT(before, 0);
    walkRight(world, 60);
    EXPECT_EQ(world.player().arsenal.slot(WeaponId::Pistol).reserve, cap);
    EXPECT_FALSE(world.pickups()[0].taken);
    EXPECT_EQ(world.pickups()[0].item.rounds, before) << "what did not fit is still there";
}

TEST(Pickups, AWeaponPickupGivesTheWeaponLoadedAndDrawsIt) {
    World world = worldWithPickups({{{2.0f, 0.5f}, PickupKind::Weapon, WeaponId::Shotgun, 10}});
    ASSERT_FALSE(world.player().arsenal.slot(WeaponId::Shotgun).owned);
    walkRight(world, 60);
    const Arsenal& arsenal = world.player().arsenal;
    const int magazine = shippedWeapons()[WeaponId::Shotgun].magazine;
    EXPECT_TRUE(arsenal.slot(WeaponId::Shotgun).owned);
    EXPECT_EQ(arsenal.current, WeaponId::Shotgun);
    EXPECT_EQ(arsenal.slot(WeaponId::Shotgun).magazine, std::min(10, magazine));
    EXPECT_EQ(arsenal.slot(WeaponId::Shotgun).reserve, 10 - std::min(10, magazine));
}

TEST(Pickups, AWeaponAlreadyOwnedCountsAsAmmo) {
    World world = worldWithPickups({{{2.0f, 0.5f}, PickupKind::Weapon, WeaponId::Pistol, 4}});
    const int before = world.player().arsenal.slot(WeaponId::Pistol).reserve;
    walkRight(world, 60);
    EXPECT_EQ(world.player().arsenal.slot(WeaponId::Pistol).reserve, before + 4);
}

TEST(Pickups, AmmoForAWeaponNotYetFoundIsKeptForIt) {
    World world = worldWithPickups({{{2.0f, 0.5f}, PickupKind::Ammo, WeaponId::Rifle, 3},
                                    {{5.0f, 0.5f}, PickupKind::Weapon, WeaponId::Rifle, 2}});
    walkRight(world, 90);
    EXPECT_EQ(world.player().arsenal.totalRounds(WeaponId::Rifle), 5);
}

TEST(Pickups, AKilledGuardDropsHisWeaponWithTheLevelsAmmo) {
    for (WeaponId weapon : {WeaponId::Pistol, WeaponId::Smg}) {
        Level level = test::flatLevel();
        level.enemies = {{{3.0f, 0.0f}, weapon, 3.0f, 4.0f, 9}};
        World world(level, shippedWeapons(), 1);
        world.mutableEnemies()[0].health = 1;
        world.step(test::buttons({Button::Fire}, {1.0f, 0.0f}));
        ASSERT_FALSE(world.enemies()[0].alive());
        ASSERT_EQ(world.pickups().size(), 1u);
        const Pickup& drop = world.pickups()[0];
        EXPECT_EQ(drop.item.weapon, weapon);
        EXPECT_EQ(drop.item.rounds, 9);
        EXPECT_EQ(drop.item.kind, weapon == WeaponId::Pistol ? PickupKind::Ammo : PickupKind::Weapon);
        bool sprayed = false, killed = false;
        for (const GameEvent& event : world.events()) {
            sprayed |= event.kind == EventKind::BloodSpray && event.subject == 0;
            killed |= event.kind == EventKind::EnemyKilled;
        }
        EXPECT_TRUE(sprayed && killed);
    }
}

} // namespace
} // namespace sw::game
