#include "level/level_file.hpp"

#include "level/level_entities.hpp"
#include "level/node_extras.hpp"

#include <cmath>
#include <filesystem>

namespace sw::game {
namespace {

// Blender has no light range and drops KHR_lights_punctual's on export, so the level
// repeats each range in its light node's extras (light_range), which Blender keeps: a
// light without a range takes it from there, and the two must agree when both are set.
void restoreLightRanges(const std::string& file, scene::Scene& scene) {
    for (size_t index = 0; index < scene.nodes.size(); ++index) {
        const scene::Node& node = scene.nodes[index];
        if (node.light < 0) continue;
        const level_detail::NodeExtras extras(file, node, static_cast<int>(index));
        if (!extras.has("light_range")) continue;
        extras.allowOnly({"light_range"});
        const float range = extras.requireNumber("light_range");
        if (!(range > 0.0f)) extras.fail("light_range must be positive, not " + std::to_string(range));
        scene::Light& light = scene.lights[static_cast<size_t>(node.light)];
        if (light.range == 0.0f) light.range = range;
        else if (std::abs(light.range - range) > 1e-3f * range)
            extras.fail("light_range " + std::to_string(range) + " disagrees with its light's range " +
                        std::to_string(light.range));
    }
}

} // namespace

LoadedLevel loadLevel(const std::string& gltfPath) {
    scene::Scene scene;
    try {
        scene = scene::loadGltf(gltfPath);
        scene::printWarnings(scene);
    } catch (const scene::LoadError& error) {
        throw LevelFileError(error.what()); // already "FILE: element: problem"
    }
    restoreLightRanges(gltfPath, scene);
    // Only the default scene is the level: walk it from its roots (depth-first, bounded by
    // the node count because sw_scene has already rejected cycles).
    level_detail::LevelAssembler assembler(gltfPath);
    std::vector<int> pending(scene.roots.rbegin(), scene.roots.rend());
    while (!pending.empty()) {
        const int index = pending.back();
        pending.pop_back();
        const scene::Node& node = scene.nodes[static_cast<std::size_t>(index)];
        assembler.addNode(node, index);
        pending.insert(pending.end(), node.children.rbegin(), node.children.rend());
    }
    LoadedLevel loaded = assembler.finish(std::filesystem::path(gltfPath).stem().string());
    loaded.scene = std::move(scene);
    return loaded;
}

const CameraZone* cameraZoneAt(const std::vector<CameraZone>& zones, glm::vec2 point) {
    const CameraZone* best = nullptr;
    auto area = [](const Aabb& box) { return (box.max.x - box.min.x) * (box.max.y - box.min.y); };
    for (const CameraZone& zone : zones)
        if (zone.box.contains(point) && (best == nullptr || area(zone.box) < area(best->box))) best = &zone;
    return best;
}

} // namespace sw::game
