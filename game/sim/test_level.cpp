#include "sim/test_level.hpp"

namespace sw::game {
namespace {

Solid box(float minX, float minY, float maxX, float maxY) { return {{{minX, minY}, {maxX, maxY}}, false}; }
Solid oneWay(float minX, float topY, float maxX) { return {{{minX, topY - 0.2f}, {maxX, topY}}, true}; }

} // namespace

Level makeTestLevel() {
    Level level;
    level.id = kTestLevelId;
    level.solids = {
        box(-6.0f, -1.0f, 29.5f, 0.0f),   // start room floor
        box(-6.0f, 0.0f, -5.0f, 12.0f),   // start room back wall
        oneWay(21.0f, 2.0f, 27.0f),       // the red balcony
        box(29.5f, -4.0f, 30.5f, 3.2f),   // wall: too high to jump from the floor, not from the balcony
        box(30.5f, -4.0f, 70.0f, -3.0f),  // lower hall floor
        box(51.6f, -3.0f, 52.0f, -1.8f),  // low wall: cover for the rifle guard
        box(70.0f, -4.0f, 71.0f, 12.0f),  // far wall
    };
    level.playerSpawn = {0.0f, 0.0f};
    level.checkpoints = {
        {{{-1.0f, 0.0f}, {1.0f, 2.0f}}, {0.0f, 0.0f}},
        {{{34.0f, -3.0f}, {36.0f, -1.0f}}, {35.0f, -3.0f}},
    };
    level.exit = {{66.0f, -3.0f}, {68.0f, -1.0f}};
    level.enemies = {
        {{16.0f, 0.0f}, WeaponId::Pistol, 13.0f, 18.0f, 12},
        {{45.0f, -3.0f}, WeaponId::Shotgun, 42.0f, 47.0f, 6},
        {{57.0f, -3.0f}, WeaponId::Rifle, 55.0f, 59.0f, 5},
    };
    level.pickups = {
        {{4.0f, 0.5f}, PickupKind::Ammo, WeaponId::Pistol, 12},
        {{24.0f, 2.5f}, PickupKind::Ammo, WeaponId::Shotgun, 6},
        {{38.0f, -2.5f}, PickupKind::Weapon, WeaponId::Smg, 30},
    };
    level.coverPoints = {{{52.6f, -3.0f}, -1}};
    level.killPlaneY = -20.0f;
    return level;
}

} // namespace sw::game

namespace sw::game {
namespace {

constexpr std::uint16_t bits(Button button) { return static_cast<std::uint16_t>(button); }
constexpr std::uint16_t kNone = 0;
constexpr std::uint16_t kRight = bits(Button::Right);
constexpr std::uint16_t kJump = bits(Button::Jump);
constexpr std::uint16_t kFire = bits(Button::Fire);

// Builds an input stream from readable steps: "hold these buttons for n steps".
class Script {
public:
    Script& hold(int steps, std::uint16_t buttons, glm::vec2 aim = {1.0f, 0.0f}) {
        replay_.frames.insert(replay_.frames.end(), static_cast<std::size_t>(steps), InputFrame{buttons, aim});
        return *this;
    }
    // Semi-automatic weapons fire on a press: press for one step, release, repeat.
    Script& tapFire(int shots, int stepsPerShot, std::uint16_t alsoHeld = kNone, glm::vec2 aim = {1.0f, 0.0f}) {
        for (int i = 0; i < shots; ++i) {
            hold(1, static_cast<std::uint16_t>(alsoHeld | kFire), aim);
            hold(stepsPerShot - 1, alsoHeld, aim);
        }
        return *this;
    }
    Replay take(std::uint64_t seed, const char* levelId) {
        replay_.seed = seed;
        replay_.levelId = levelId;
        return std::move(replay_);
    }

private:
    Replay replay_;
};

} // namespace

Replay makeTestLevelDemo() {
    Script script;
    script.hold(40, kRight)              // walk over the pistol ammo at x=4
        .hold(20, kNone)
        .tapFire(8, 20)                  // the pistol guard patrols into range
        .hold(170, kRight)               // over his dropped ammo to the balcony's foot
        .hold(20, kRight | kJump)        // onto the red balcony
        .hold(42, kRight)
        .hold(25, kRight | kJump)        // over the wall, down into the hall
        .hold(91, kRight)                // the checkpoint, then the SMG at x=38
        .hold(80, kFire)                 // the shotgun guard, before he is close enough
        .hold(100, kRight)               // take his shotgun, up to the low wall
        .tapFire(6, 52)                  // the rifle guard, whenever he peeks over his cover
        .hold(20, kRight | kJump)        // over the low wall, past his rifle
        .hold(160, kRight);              // to the exit
    return script.take(kTestLevelDemoSeed, kTestLevelId);
}

} // namespace sw::game
