// sw_level_summary LEVEL.gltf: what the game reads from a level, one sorted line per
// thing, numbers to the millimetre: collision, entities, camera zones, emitters and
// lights. Two files that load into the same level print the same text, so the Blender
// round trip (run_blender_roundtrip.sh) compares the original's and the re-export's.
#include "level/level_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

namespace {

std::string number(float value) {
    char text[32];
    const float rounded = std::round(value * 1000.0f) / 1000.0f;
    std::snprintf(text, sizeof text, "%.3f", static_cast<double>(rounded == 0.0f ? 0.0f : rounded));
    return text;
}

std::string vec(glm::vec2 v) { return number(v.x) + " " + number(v.y); }
std::string vec(glm::vec3 v) { return number(v.x) + " " + number(v.y) + " " + number(v.z); }
std::string box(const sw::game::Aabb& b) { return vec(b.min) + " .. " + vec(b.max); }

// Light intensities compared to a thousandth of themselves: Blender converts them to
// watts and back.
std::string relative(float value) {
    if (value == 0.0f) return "0";
    const float magnitude = std::pow(10.0f, std::floor(std::log10(std::abs(value))) - 2.0f);
    return number(std::round(value / magnitude) * magnitude);
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s LEVEL.gltf\n", argv[0]);
        return 2;
    }
    try {
        const sw::game::LoadedLevel loaded = sw::game::loadLevel(argv[1]);
        const sw::game::Level& level = loaded.level;
        std::vector<std::string> lines;
        for (const auto& solid : level.solids) lines.push_back("solid " + box(solid.box) + (solid.oneWay ? " one-way" : ""));
        lines.push_back("spawn " + vec(level.playerSpawn));
        lines.push_back("exit " + box(level.exit));
        lines.push_back("kill_plane " + number(level.killPlaneY));
        for (const auto& c : level.checkpoints) lines.push_back("checkpoint " + box(c.trigger) + " respawn " + vec(c.respawnFeet));
        for (const auto& e : level.enemies)
            lines.push_back("enemy " + vec(e.feet) + " " + std::string(sw::game::weaponName(e.weapon)) + " patrol " +
                            number(e.patrolMinX) + " " + number(e.patrolMaxX) + " drops " + std::to_string(e.dropAmmo));
        for (const auto& p : level.pickups)
            lines.push_back("pickup " + vec(p.position) + (p.kind == sw::game::PickupKind::Ammo ? " ammo " : " weapon ") +
                            std::string(sw::game::weaponName(p.weapon)) + " " + std::to_string(p.rounds));
        for (const auto& c : level.coverPoints) lines.push_back("cover " + vec(c.feet) + " " + std::to_string(c.shieldsFrom));
        for (const auto& z : loaded.cameraZones) lines.push_back("camera_zone " + z.name + " " + box(z.box) + " zoom " + number(z.zoom));
        for (const auto& e : loaded.emitters)
            lines.push_back("emitter " + e.name + " " + e.effect + " " + vec(e.position) + " " + number(e.particlesPerSecond));
        for (const auto& node : loaded.scene.nodes) {
            if (node.light < 0) continue;
            const sw::scene::Light& light = loaded.scene.lights[static_cast<size_t>(node.light)];
            lines.push_back("light " + light.name + " type " + std::to_string(static_cast<int>(light.type)) + " at " +
                            vec(glm::vec3(node.world[3])) + " colour " + vec(light.color) + " intensity " +
                            relative(light.intensity) + " range " + number(light.range));
        }
        std::sort(lines.begin(), lines.end());
        for (const auto& line : lines) std::printf("%s\n", line.c_str());
        return 0;
    } catch (const std::exception& error) {
        std::fprintf(stderr, "sw_level_summary: %s\n", error.what());
        return 1;
    }
}
