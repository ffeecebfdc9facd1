#include "level/level_entities.hpp"

#include <algorithm>

namespace sw::game::level_detail {
namespace {

WeaponId weaponFromName(const NodeExtras& extras, const std::string& name) {
    for (int i = 0; i < kWeaponCount; ++i)
        if (weaponName(static_cast<WeaponId>(i)) == name) return static_cast<WeaponId>(i);
    extras.fail("weapon '" + name + "' is not one of pistol, shotgun, smg, rifle");
}

// Effects are looked up by name in the renderer; keep names plain so they match exactly.
bool isEffectName(const std::string& name) {
    return !name.empty() && name.size() <= 64 &&
           std::all_of(name.begin(), name.end(), [](char c) { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_'; });
}

constexpr int kMaxRounds = 10000;

template <typename T>
std::vector<T> sortedByName(std::vector<std::pair<std::string, T>> named) {
    std::sort(named.begin(), named.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<T> values;
    values.reserve(named.size());
    for (auto& entry : named) values.push_back(std::move(entry.second));
    return values;
}

} // namespace

void LevelAssembler::addNode(const scene::Node& node, int nodeIndex) {
    const NodeExtras extras(file_, node, nodeIndex);
    const bool collision = extras.has("collision"), entity = extras.has("entity");
    if (!collision && !entity) return;
    if (collision && entity) extras.fail("has both 'collision' and 'entity'; a node is one or the other");
    if (node.name.empty()) extras.fail("level nodes need a name (lists are ordered by name, and errors cite it)");
    const auto [previous, inserted] = nodeByName_.emplace(node.name, nodeIndex);
    if (!inserted) extras.fail("the name is also used by nodes[" + std::to_string(previous->second) + "]; level node names must be unique");
    if (collision) addCollision(extras);
    else addEntity(extras);
}

void LevelAssembler::addCollision(const NodeExtras& extras) {
    extras.allowOnly({"collision"});
    const std::string kind = extras.requireString("collision");
    if (kind != "solid" && kind != "one_way") extras.fail("collision '" + kind + "' is not one of solid, one_way");
    solids_.push_back({extras.nodeName(), Solid{extras.box(), kind == "one_way"}});
}

void LevelAssembler::addEntity(const NodeExtras& extras) {
    const std::string kind = extras.requireString("entity");
    const std::string& name = extras.nodeName();
    const glm::vec3 origin = extras.origin();
    const glm::vec2 at{origin.x, origin.y};
    if (kind == "player_spawn") {
        extras.allowOnly({"entity"});
        spawns_.push_back({name, at});
    } else if (kind == "enemy") {
        extras.allowOnly({"entity", "weapon", "patrol", "drop_ammo"});
        EnemySpawn enemy;
        enemy.feet = at;
        enemy.weapon = weaponFromName(extras, extras.requireString("weapon"));
        const glm::vec2 patrol = extras.requireRange("patrol");
        enemy.patrolMinX = at.x + patrol.x;
        enemy.patrolMaxX = at.x + patrol.y;
        enemy.dropAmmo = extras.requireInteger("drop_ammo", 0, kMaxRounds);
        enemies_.push_back({name, enemy});
    } else if (kind == "pickup") {
        extras.allowOnly({"entity", "item", "weapon", "rounds"});
        PickupSpawn pickup;
        pickup.position = at;
        const std::string item = extras.requireString("item");
        if (item != "ammo" && item != "weapon") extras.fail("item '" + item + "' is not one of ammo, weapon");
        pickup.kind = item == "ammo" ? PickupKind::Ammo : PickupKind::Weapon;
        pickup.weapon = weaponFromName(extras, extras.requireString("weapon"));
        pickup.rounds = extras.requireInteger("rounds", pickup.kind == PickupKind::Ammo ? 1 : 0, kMaxRounds);
        pickups_.push_back({name, pickup});
    } else if (kind == "checkpoint") {
        extras.allowOnly({"entity"});
        const Aabb trigger = extras.box();
        // Respawn on the trigger's floor, in its middle: the box is authored standing on a floor.
        checkpoints_.push_back({name, Checkpoint{trigger, {trigger.center().x, trigger.min.y}}});
    } else if (kind == "exit") {
        extras.allowOnly({"entity"});
        exits_.push_back({name, extras.box()});
    } else if (kind == "cover") {
        extras.allowOnly({"entity", "shields_from"});
        const std::string side = extras.requireString("shields_from");
        if (side != "left" && side != "right") extras.fail("shields_from '" + side + "' is not one of left, right");
        cover_.push_back({name, CoverPoint{at, side == "right" ? 1 : -1}});
    } else if (kind == "camera_zone") {
        extras.allowOnly({"entity", "zoom"});
        const float zoom = extras.requireNumber("zoom");
        if (!(zoom >= 0.1f && zoom <= 10.0f)) extras.fail("zoom must be 0.1 to 10, got " + std::to_string(zoom));
        cameraZones_.push_back({name, CameraZone{name, extras.box(), zoom}});
    } else if (kind == "emitter") {
        extras.allowOnly({"entity", "effect", "rate"});
        const std::string effect = extras.requireString("effect");
        if (!isEffectName(effect)) extras.fail("effect '" + effect + "' must be lower-case letters, digits and '_' (at most 64)");
        const float rate = extras.optionalNumber("rate", 20.0f);
        if (!(rate > 0.0f && rate <= 10000.0f)) extras.fail("rate must be above 0 and at most 10000 particles per second");
        emitters_.push_back({name, ParticleEmitter{name, effect, origin, rate}});
    } else if (kind == "kill_plane") {
        extras.allowOnly({"entity"});
        killPlanes_.push_back({name, at.y});
    } else {
        extras.fail("unknown entity '" + kind +
                    "' (expected player_spawn, enemy, pickup, checkpoint, exit, cover, camera_zone, emitter, kill_plane)");
    }
}

LoadedLevel LevelAssembler::finish(std::string levelId) {
    auto failLevel = [&](const std::string& problem) { throw LevelFileError(file_ + ": " + problem); };
    auto exactlyOne = [&](std::size_t count, const char* what) {
        if (count == 0) failLevel(std::string("no ") + what + " (a node with extras {\"entity\": \"" + what + "\"})");
        if (count > 1) failLevel(std::string("more than one ") + what + " (" + std::to_string(count) + " nodes)");
    };
    exactlyOne(spawns_.size(), "player_spawn");
    exactlyOne(exits_.size(), "exit");
    if (killPlanes_.size() > 1) failLevel("more than one kill_plane (" + std::to_string(killPlanes_.size()) + " nodes)");
    if (solids_.empty()) failLevel("no collision boxes (nodes with extras {\"collision\": \"solid\"})");

    LoadedLevel loaded;
    Level& level = loaded.level;
    level.id = std::move(levelId);
    level.playerSpawn = spawns_.front().second;
    level.exit = exits_.front().second;
    level.solids = sortedByName(std::move(solids_));
    level.checkpoints = sortedByName(std::move(checkpoints_));
    level.enemies = sortedByName(std::move(enemies_));
    level.pickups = sortedByName(std::move(pickups_));
    level.coverPoints = sortedByName(std::move(cover_));
    if (!killPlanes_.empty()) {
        level.killPlaneY = killPlanes_.front().second;
    } else {
        // Without one: 10 m below the lowest box, so falling out of the level still kills.
        float lowest = level.solids.front().box.min.y;
        for (const Solid& solid : level.solids) lowest = std::min(lowest, solid.box.min.y);
        level.killPlaneY = lowest - 10.0f;
    }
    if (level.playerSpawn.y <= level.killPlaneY) failLevel("the player_spawn is below the kill_plane");
    loaded.cameraZones = sortedByName(std::move(cameraZones_));
    loaded.emitters = sortedByName(std::move(emitters_));
    return loaded;
}

} // namespace sw::game::level_detail
