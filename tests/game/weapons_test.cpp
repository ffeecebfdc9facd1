// Fire rate, reload time, magazines, pellets and spread, for every weapon in the table.
#include "test_support.hpp"

#include "sim/arsenal.hpp"
#include "sim/hitscan.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace sw::game {
namespace {

using test::shippedWeapons;

constexpr WeaponId kAllWeapons[] = {WeaponId::Pistol, WeaponId::Shotgun, WeaponId::Smg, WeaponId::Rifle};

Arsenal armedWith(WeaponId id) {
    Arsenal arsenal;
    arsenal.give(id, shippedWeapons());
    arsenal.current = id;
    return arsenal;
}

TEST(Weapons, FireRateIsOneShotPerFireInterval) {
    for (WeaponId id : kAllWeapons) {
        const WeaponStats& stats = shippedWeapons()[id];
        Arsenal arsenal = armedWith(id);
        arsenal.slot(id).magazine = 100000; // the rate alone, no reloads
        constexpr int kSteps = 600;
        int shots = 0;
        for (int step = 0; step < kSteps; ++step) {
            arsenal.advance(shippedWeapons());
            if (arsenal.fire(shippedWeapons())) ++shots;
        }
        EXPECT_EQ(shots, (kSteps - 1) / stats.fireIntervalSteps + 1) << weaponName(id);
    }
}

TEST(Weapons, AMagazineEmptiesAfterItsRoundsAndAReloadTakesTheReloadTime) {
    for (WeaponId id : kAllWeapons) {
        const WeaponStats& stats = shippedWeapons()[id];
        Arsenal arsenal = armedWith(id);
        arsenal.addAmmo(id, stats.ammoCap, shippedWeapons());
        int shots = 0;
        for (int step = 0; step < 100000 && arsenal.currentSlot().magazine > 0; ++step) {
            arsenal.advance(shippedWeapons());
            if (arsenal.fire(shippedWeapons())) ++shots;
        }
        EXPECT_EQ(shots, stats.magazine) << weaponName(id);
        EXPECT_FALSE(arsenal.fire(shippedWeapons()));

        ASSERT_TRUE(arsenal.startReload(shippedWeapons())) << weaponName(id);
        int steps = 0;
        while (arsenal.reloading()) {
            arsenal.advance(shippedWeapons());
            ++steps;
        }
        EXPECT_EQ(steps, std::max(1, stats.reloadSteps)) << weaponName(id);
        EXPECT_EQ(arsenal.currentSlot().magazine, std::min(stats.magazine, stats.ammoCap)) << weaponName(id);
        EXPECT_EQ(arsenal.currentSlot().reserve, stats.ammoCap - std::min(stats.magazine, stats.ammoCap)) << weaponName(id);
    }
}

TEST(Weapons, ALoadedWeaponCannotFireWhileReloading) {
    Arsenal arsenal = armedWith(WeaponId::Rifle);
    arsenal.slot(WeaponId::Rifle).magazine = 1;
    arsenal.slot(WeaponId::Rifle).reserve = 10;
    ASSERT_TRUE(arsenal.startReload(shippedWeapons()));
    while (arsenal.reloading()) {
        EXPECT_FALSE(arsenal.fire(shippedWeapons()));
        arsenal.advance(shippedWeapons());
    }
    EXPECT_EQ(arsenal.currentSlot().magazine, shippedWeapons()[WeaponId::Rifle].magazine);
    EXPECT_TRUE(arsenal.fire(shippedWeapons()));
}

TEST(Weapons, ReloadLoadsOnlyWhatTheReserveHolds) {
    Arsenal arsenal = armedWith(WeaponId::Smg);
    arsenal.slot(WeaponId::Smg).magazine = 0;
    arsenal.slot(WeaponId::Smg).reserve = 7;
    ASSERT_TRUE(arsenal.startReload(shippedWeapons()));
    while (arsenal.reloading()) arsenal.advance(shippedWeapons());
    EXPECT_EQ(arsenal.currentSlot().magazine, 7);
    EXPECT_EQ(arsenal.currentSlot().reserve, 0);
    EXPECT_FALSE(arsenal.startReload(shippedWeapons())) << "nothing left to load";
}

TEST(Weapons, SwitchingCyclesOwnedWeaponsAndCancelsAReload) {
    Arsenal arsenal = armedWith(WeaponId::Pistol);
    arsenal.give(WeaponId::Rifle, shippedWeapons());
    arsenal.slot(WeaponId::Pistol).magazine = 0;
    arsenal.slot(WeaponId::Pistol).reserve = 10;
    ASSERT_TRUE(arsenal.startReload(shippedWeapons()));
    ASSERT_TRUE(arsenal.cycle(1));
    EXPECT_EQ(arsenal.current, WeaponId::Rifle); // shotgun and SMG are not owned: skipped
    EXPECT_FALSE(arsenal.reloading());
    ASSERT_TRUE(arsenal.cycle(1));
    EXPECT_EQ(arsenal.current, WeaponId::Pistol);
    EXPECT_EQ(arsenal.currentSlot().magazine, 0) << "the cancelled reload loaded nothing";
    ASSERT_TRUE(arsenal.cycle(-1));
    EXPECT_EQ(arsenal.current, WeaponId::Rifle);
}

TEST(Weapons, SpreadStaysWithinTheConeAndIsTheSameForTheSameSeed) {
    for (WeaponId id : kAllWeapons) {
        const float spread = shippedWeapons()[id].spreadRadians;
        Pcg32 first(99), second(99), other(100);
        bool anyDifferent = false;
        float widest = 0.0f;
        for (int i = 0; i < 2000; ++i) {
            const glm::vec2 a = deviate({1.0f, 0.0f}, spread, first);
            const glm::vec2 b = deviate({1.0f, 0.0f}, spread, second);
            const glm::vec2 c = deviate({1.0f, 0.0f}, spread, other);
            ASSERT_EQ(a, b);
            if (a != c) anyDifferent = true;
            const float angle = std::fabs(std::atan2(a.y, a.x));
            ASSERT_LE(angle, spread + 1e-5f) << weaponName(id);
            widest = std::max(widest, angle);
        }
        EXPECT_TRUE(anyDifferent || spread == 0.0f) << weaponName(id);
        EXPECT_GT(widest, spread * 0.9f) << weaponName(id) << ": the whole cone is used";
    }
}

TEST(Weapons, TheWeaponsDifferTheWayTheSpecSays) {
    const WeaponTable& table = shippedWeapons();
    const WeaponStats& pistol = table[WeaponId::Pistol];
    const WeaponStats& shotgun = table[WeaponId::Shotgun];
    const WeaponStats& smg = table[WeaponId::Smg];
    const WeaponStats& rifle = table[WeaponId::Rifle];
    EXPECT_GT(shotgun.pellets, 1);
    EXPECT_LT(shotgun.damage, pistol.damage);                       // low-damage pellets ...
    EXPECT_GT(shotgun.damage * shotgun.pellets, rifle.damage);      // ... deadly up close
    EXPECT_LT(shotgun.range, pistol.range);                         // weak at range
    EXPECT_LT(smg.fireIntervalSteps, pistol.fireIntervalSteps);     // very fast
    EXPECT_GT(smg.spreadRadians, pistol.spreadRadians);             // very inaccurate
    EXPECT_GT(rifle.damage, pistol.damage * 2);                     // heavy damage
    EXPECT_LT(rifle.spreadRadians, pistol.spreadRadians);           // accurate
    EXPECT_GT(rifle.range, smg.range);                              // best at range
    EXPECT_GT(rifle.fireIntervalSteps, pistol.fireIntervalSteps);   // slow to fire ...
    EXPECT_GT(rifle.reloadSteps, pistol.reloadSteps);               // ... and to reload
}

TEST(Hitscan, APelletStopsAtTheNearerOfWallAndTarget) {
    Level level = test::flatLevel();
    level.solids.push_back(test::solid(5.0f, 0.0f, 5.2f, 3.0f));
    const std::vector<Aabb> behindWall{{{8.0f, 0.0f}, {8.8f, 1.8f}}};
    const PelletResult blocked = tracePellet(level, {0.0f, 1.0f}, {1.0f, 0.0f}, 50.0f, behindWall);
    EXPECT_EQ(blocked.target, -1);
    EXPECT_TRUE(blocked.hitLevel);
    EXPECT_FLOAT_EQ(blocked.distance, 5.0f);

    const std::vector<Aabb> targets{{{3.0f, 0.0f}, {3.8f, 1.8f}}, {{2.0f, 0.0f}, {2.8f, 1.8f}}};
    const PelletResult hit = tracePellet(level, {0.0f, 1.0f}, {1.0f, 0.0f}, 50.0f, targets);
    EXPECT_EQ(hit.target, 1); // the nearer one, though listed second
    EXPECT_FLOAT_EQ(hit.distance, 2.0f);

    const PelletResult outOfRange = tracePellet(level, {0.0f, 1.0f}, {1.0f, 0.0f}, 1.5f, targets);
    EXPECT_EQ(outOfRange.target, -1);
    EXPECT_FALSE(outOfRange.hitLevel);
}

// A world with the player at x = 0 and one guard at x = guardX, facing away.
World duelWorld(float guardX, WeaponId playerWeapon, std::uint64_t seed = 1) {
    Level level = test::flatLevel();
    level.enemies = {{{guardX, 0.0f}, WeaponId::Shotgun, guardX, guardX + 1.0f, 4}};
    World world(level, shippedWeapons(), seed);
    Player& player = world.mutablePlayer();
    player.arsenal.give(playerWeapon, shippedWeapons());
    player.arsenal.current = playerWeapon;
    for (int i = 0; i < 5; ++i) world.step({}); // settle on the floor
    return world;
}

int countEvents(const World& world, EventKind kind) {
    int count = 0;
    for (const GameEvent& event : world.events()) count += event.kind == kind ? 1 : 0;
    return count;
}

TEST(Weapons, AShotTracesOnePelletPerPelletOfTheWeapon) {
    for (WeaponId id : kAllWeapons) {
        World world = duelWorld(40.0f, id);
        world.step(test::buttons({Button::Fire}, {1.0f, 0.0f}));
        EXPECT_EQ(countEvents(world, EventKind::Shot), 1) << weaponName(id);
        EXPECT_EQ(countEvents(world, EventKind::Tracer), shippedWeapons()[id].pellets) << weaponName(id);
    }
}

TEST(Weapons, SemiAutomaticWeaponsFireOncePerPressAutomaticOnesWhileHeld) {
    for (WeaponId id : kAllWeapons) {
        World world = duelWorld(40.0f, id);
        int shots = 0;
        for (int step = 0; step < 120; ++step) {
            world.step(test::buttons({Button::Fire}, {1.0f, 0.0f}));
            shots += countEvents(world, EventKind::Shot);
        }
        const WeaponStats& stats = shippedWeapons()[id];
        if (stats.automatic)
            EXPECT_EQ(shots, std::min(stats.magazine, 119 / stats.fireIntervalSteps + 1)) << weaponName(id);
        else
            EXPECT_EQ(shots, 1) << weaponName(id);
    }
}

TEST(Weapons, HitsDamageTheGuardAndSprayBlood) {
    World world = duelWorld(4.0f, WeaponId::Rifle);
    const int before = world.enemies()[0].health;
    const float guardFrontFace = world.enemies()[0].box(world.config().enemy).min.x;
    world.step(test::buttons({Button::Fire}, {1.0f, 0.0f}));
    EXPECT_EQ(world.enemies()[0].health, before - shippedWeapons()[WeaponId::Rifle].damage);
    EXPECT_EQ(countEvents(world, EventKind::EnemyHit), 1);
    ASSERT_EQ(countEvents(world, EventKind::BloodSpray), 1);
    for (const GameEvent& event : world.events()) {
        if (event.kind != EventKind::BloodSpray) continue;
        EXPECT_GT(event.amount, 0.0f);
        EXPECT_GT(event.direction.x, 0.9f); // sprays the way the bullet travelled
        EXPECT_NEAR(event.position.x, guardFrontFace, 1e-4f);
    }
    EXPECT_GT(world.enemies()[0].hitStunStepsLeft, 0) << "hit reaction";
}

TEST(Weapons, TheSpreadOfAWholeGameDependsOnlyOnTheSeed) {
    auto tracerDirections = [](std::uint64_t seed) {
        World world = duelWorld(40.0f, WeaponId::Shotgun, seed);
        world.step(test::buttons({Button::Fire}, {1.0f, 0.0f}));
        std::vector<glm::vec2> directions;
        for (const GameEvent& event : world.events())
            if (event.kind == EventKind::Tracer) directions.push_back(event.direction);
        return directions;
    };
    EXPECT_EQ(tracerDirections(5), tracerDirections(5));
    EXPECT_NE(tracerDirections(5), tracerDirections(6));
}

} // namespace
} // namespace sw::game
