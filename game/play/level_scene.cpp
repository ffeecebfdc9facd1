#include "level_scene.hpp"

#include "scene_merge.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>

namespace sw::game {
namespace {

// The level's plane is z = 0; boxes get depth so they read as walls and floors.
constexpr float kSolidDepth = 4.0f;

// A unit cube centred on the origin, with per-face normals, tangents and UVs.
scene::Mesh unitCube(int material) {
    scene::Primitive primitive;
    const glm::vec3 normals[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    const glm::vec3 tangents[6] = {{0, 0, -1}, {0, 0, 1}, {1, 0, 0}, {1, 0, 0}, {1, 0, 0}, {-1, 0, 0}};
    for (int face = 0; face < 6; ++face) {
        const glm::vec3 n = normals[face], t = tangents[face], b = glm::cross(n, t);
        const uint32_t base = static_cast<uint32_t>(primitive.vertices.size());
        const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
        for (const auto& c : corners) {
            scene::Vertex v;
            v.position = 0.5f * (n + t * c[0] + b * c[1]);
            v.normal = n;
            v.tangent = glm::vec4(t, 1.0f);
            v.uv = glm::vec2(c[0] * 0.5f + 0.5f, 0.5f - c[1] * 0.5f);
            primitive.vertices.push_back(v);
        }
        for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) primitive.indices.push_back(base + i);
    }
    primitive.material = material;
    primitive.bounds = {glm::vec3(-0.5f), glm::vec3(0.5f)};
    scene::Mesh mesh;
    mesh.primitives.push_back(std::move(primitive));
    return mesh;
}

int addMaterial(scene::Scene& scene, const char* name, glm::vec4 color, float specular, glm::vec3 emissive = glm::vec3(0)) {
    scene::Material m;
    m.name = name;
    m.baseColorFactor = color;
    m.specularStrength = specular;
    m.shininess = 24.0f;
    m.emissiveFactor = emissive;
    scene.materials.push_back(m);
    return static_cast<int>(scene.materials.size()) - 1;
}

int addBox(scene::Scene& scene, const std::string& name, int mesh, const glm::vec3& center, const glm::vec3& size) {
    scene::Node node;
    node.name = name;
    node.mesh = mesh;
    node.local = glm::scale(glm::translate(glm::mat4(1.0f), center), size);
    node.world = node.local;
    scene.nodes.push_back(node);
    scene.roots.push_back(static_cast<int>(scene.nodes.size()) - 1);
    return static_cast<int>(scene.nodes.size()) - 1;
}

glm::mat4 boxTransform(const Aabb& box, float depth) {
    const glm::vec2 center = box.center(), size = box.max - box.min;
    return glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(center, 0.0f)), glm::vec3(size, depth));
}

// The art direction: neutral greys for the ship, bright primaries for what matters to play.
struct Palette {
    int steel, oneWay, ammo, weapon, exit;
};

CharacterNodes addCharacter(scene::Scene& scene, const CharacterRig& rig) {
    const scene::AppendedScene copy = scene::appendScene(scene, rig.scene());
    return {copy.nodeOffset, copy.nodeOffset + rig.bodyNode()};
}

} // namespace

LevelScene buildLevelScene(const World& world, const PlayableLevel& playable, const CharacterRigs& rigs) {
    LevelScene level;
    level.cameraZones = playable.cameraZones;
    scene::Scene& s = level.scene;
    const bool fromGltf = playable.scene.has_value();
    if (fromGltf) s = *playable.scene;
    s.sourcePath = "level " + world.level().id;
    const Palette palette{addMaterial(s, "steel", {0.55f, 0.57f, 0.60f, 1.0f}, 0.35f),
                          addMaterial(s, "red platform", {0.85f, 0.12f, 0.10f, 1.0f}, 0.6f),
                          addMaterial(s, "ammo", {0.95f, 0.85f, 0.10f, 1.0f}, 0.5f, {0.3f, 0.25f, 0.0f}),
                          addMaterial(s, "weapon", {0.10f, 0.80f, 0.30f, 1.0f}, 0.5f, {0.0f, 0.25f, 0.05f}),
                          addMaterial(s, "exit", {0.20f, 0.95f, 0.40f, 1.0f}, 0.2f, {0.1f, 0.6f, 0.2f})};
    auto meshFor = [&](int material) {
        s.meshes.push_back(unitCube(material));
        return static_cast<int>(s.meshes.size()) - 1;
    };
    const int steelMesh = meshFor(palette.steel), oneWayMesh = meshFor(palette.oneWay), ammoMesh = meshFor(palette.ammo),
              weaponMesh = meshFor(palette.weapon), exitMesh = meshFor(palette.exit);

    for (size_t i = 0; !fromGltf && i < world.level().solids.size(); ++i) {
        const Solid& solid = world.level().solids[i];
        const int node = addBox(s, "solid " + std::to_string(i), solid.oneWay ? oneWayMesh : steelMesh, {}, glm::vec3(1.0f));
        s.nodes[static_cast<size_t>(node)].world = boxTransform(solid.box, solid.oneWay ? 1.5f : kSolidDepth);
    }
    if (!fromGltf) {
        const int exit = addBox(s, "exit", exitMesh, {}, glm::vec3(1.0f));
        s.nodes[static_cast<size_t>(exit)].world = boxTransform(world.level().exit, 0.2f);
    }

    level.player = addCharacter(s, rigs.prisoner);
    for (size_t i = 0; i < world.enemies().size(); ++i) level.enemies.push_back(addCharacter(s, rigs.guard));
    // Every guard can drop what it carried: room for the level's pickups and one drop each.
    for (size_t i = 0; i < world.pickups().size() + world.enemies().size(); ++i) {
        const bool weapon = i < world.pickups().size() && world.pickups()[i].item.kind == PickupKind::Weapon;
        level.pickupNodes.push_back(addBox(s, "pickup " + std::to_string(i), weapon ? weaponMesh : ammoMesh, {}, glm::vec3(1.0f)));
    }
    // Moving nodes start where the world has them, so bounds and the first frame are right.
    // (The characters' copies keep their hierarchy; their poses come from the presenter.)
    for (auto& node : s.nodes)
        if (node.parent < 0 && node.skin < 0) node.local = node.world;
    if (fromGltf) return level; // the level brings its own lights

    scene::Light sun;
    sun.name = "ship lights";
    sun.intensity = 1.3f;
    sun.color = {0.95f, 0.97f, 1.0f};
    s.lights.push_back(sun);
    scene::Node sunNode;
    sunNode.name = "sun";
    sunNode.light = 0;
    // Down, from the camera's side and a little from the left: shadows fall on the back walls.
    sunNode.world = glm::inverse(glm::lookAtRH(glm::vec3(0), glm::vec3(0.35f, -1.0f, -0.45f), glm::vec3(0, 0, -1)));
    s.nodes.push_back(sunNode);
    s.roots.push_back(static_cast<int>(s.nodes.size()) - 1);
    return level;
}

void updateLevelScene(render::RenderWorld& view, const LevelScene& level, const World& world, float alpha) {
    const Player& player = world.player();
    const glm::vec2 playerFeet = glm::mix(player.previousFeet, player.feet, alpha);
    for (size_t i = 0; i < level.pickupNodes.size(); ++i) {
        const bool shown = i < world.pickups().size() && !world.pickups()[i].taken;
        view.setVisible(level.pickupNodes[i], shown);
        if (shown) view.setNodeWorld(level.pickupNodes[i], boxTransform(world.pickups()[i].box(), 0.6f));
    }
    // The side camera of a 2.5D game: level with the player, a little above, looking in;
    // each room's camera zone sets how close.
    const CameraZone* zone = cameraZoneAt(level.cameraZones, playerFeet);
    const float distance = 16.0f / (zone ? std::max(zone->zoom, 0.1f) : 1.0f);
    const glm::vec3 target(playerFeet.x, playerFeet.y + 1.5f, 0.0f);
    view.setCamera({glm::lookAtRH(target + glm::vec3(0.0f, distance * 0.125f, distance), target, glm::vec3(0, 1, 0)),
                    glm::radians(45.0f), 0.5f, 80.0f});
}

} // namespace sw::game
