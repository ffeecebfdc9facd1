#include "level/level_file.hpp"

#include "level/level_entities.hpp"

#include <filesystem>

namespace sw::game {

LoadedLevel loadLevel(const std::string& gltfPath) {
    scene::Scene scene;
    try {
        scene = scene::loadGltf(gltfPath);
    } catch (const scene::LoadError& error) {
        throw LevelFileError(error.what()); // already "FILE: element: problem"
    }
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
