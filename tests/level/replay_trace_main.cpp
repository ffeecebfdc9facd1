// sw_level_replay_trace LEVEL.gltf REPLAY [EVERY]: plays a replay on a glTF level and
// prints the player's state every EVERY steps (default 30) and every notable event.
// A helper for writing demos by hand (tools/level/make_demo.py), not a test.
#include "level/level_file.hpp"
#include "sim/replay_file.hpp"
#include "sim/world.hpp"

#include <cstdio>
#include <cstdlib>
#include <exception>

namespace {

const char* eventName(sw::game::EventKind kind) {
    using sw::game::EventKind;
    switch (kind) {
    case EventKind::EnemyHit: return "enemy hit";
    case EventKind::EnemyKilled: return "ENEMY KILLED";
    case EventKind::PlayerHurt: return "player hurt";
    case EventKind::PlayerDied: return "PLAYER DIED";
    case EventKind::PlayerRespawned: return "player respawned";
    case EventKind::WeaponSwitched: return "weapon switched";
    case EventKind::PickupTaken: return "pickup taken";
    case EventKind::CheckpointReached: return "checkpoint";
    case EventKind::LevelComplete: return "LEVEL COMPLETE";
    default: return nullptr;
    }
}

} // namespace

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: %s LEVEL.gltf REPLAY [EVERY]\n", argv[0]);
        return 2;
    }
    try {
        const auto loaded = sw::game::loadLevel(argv[1]);
        const auto replay = sw::game::readReplay(argv[2]);
        const int every = argc > 3 ? std::atoi(argv[3]) : 30;
        sw::game::World world(loaded.level, sw::game::loadWeaponTable(SW_WEAPONS_JSON), replay.seed);
        for (std::size_t i = 0; i < replay.frames.size() && world.status() == sw::game::WorldStatus::Playing; ++i) {
            world.step(replay.frames[i]);
            const auto& p = world.player();
            for (const auto& event : world.events())
                if (const char* name = eventName(event.kind))
                    std::printf("  step %zu: %s subject %d amount %.1f\n", i + 1, name, event.subject, static_cast<double>(event.amount));
            if ((i + 1) % static_cast<std::size_t>(every) == 0)
                std::printf("step %zu x %.2f y %.2f vx %.1f grounded %d hp %d weapon %d mag %d reserve %d\n", i + 1,
                            static_cast<double>(p.feet.x), static_cast<double>(p.feet.y), static_cast<double>(p.velocity.x),
                            p.grounded ? 1 : 0, p.health, static_cast<int>(p.arsenal.current), p.arsenal.currentSlot().magazine,
                            p.arsenal.currentSlot().reserve);
        }
        const auto& p = world.player();
        std::printf("end: steps %llu status %s deaths %d x %.2f y %.2f hp %d hash %016llx\n",
                    static_cast<unsigned long long>(world.stepCount()),
                    world.status() == sw::game::WorldStatus::Complete ? "complete" : "playing", world.deaths(),
                    static_cast<double>(p.feet.x), static_cast<double>(p.feet.y), p.health,
                    static_cast<unsigned long long>(world.stateHash()));
        return world.status() == sw::game::WorldStatus::Complete ? 0 : 1;
    } catch (const std::exception& error) {
        std::fprintf(stderr, "%s\n", error.what());
        return 1;
    }
}
