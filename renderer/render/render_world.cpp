#include "render_world.hpp"

#include <stdexcept>
#include <string>

namespace sw::render {

RenderWorld::RenderWorld(const scene::Scene& scene)
    : scene_(scene), visible_(scene.nodes.size(), 1), shown_(scene.nodes.size(), 1), versions_(scene.nodes.size(), 0) {
    worlds_.reserve(scene.nodes.size());
    for (const scene::Node& node : scene.nodes) worlds_.push_back(node.world);
}

size_t RenderWorld::index(int node) const {
    if (node < 0 || static_cast<size_t>(node) >= worlds_.size())
        throw std::out_of_range("render world: no node " + std::to_string(node) + " (the scene has " +
                                std::to_string(worlds_.size()) + ")");
    return static_cast<size_t>(node);
}

void RenderWorld::place(int node, const glm::mat4& world) {
    worlds_[index(node)] = world;
    versions_[index(node)] = ++changes_;
    for (int child : scene_.nodes[index(node)].children) place(child, world * scene_.nodes[static_cast<size_t>(child)].local);
}

void RenderWorld::setNodeWorld(int node, const glm::mat4& world) {
    if (worlds_[index(node)] == world) return; // unchanged: nothing to redo
    place(node, world);
}

void RenderWorld::setVisible(int node, bool visible) {
    if ((visible_[index(node)] != 0) == visible) return;
    visible_[index(node)] = visible ? 1 : 0;
    const int parent = scene_.nodes[index(node)].parent;
    show(node, parent < 0 || shown_[index(parent)] != 0);
}

void RenderWorld::show(int node, bool ancestorsShown) {
    const uint8_t shown = ancestorsShown && visible_[index(node)] ? 1 : 0;
    if (shown != shown_[index(node)]) {
        shown_[index(node)] = shown;
        versions_[index(node)] = ++changes_;
    }
    for (int child : scene_.nodes[index(node)].children) show(child, shown != 0);
}

void RenderWorld::setSkinPose(int node, std::span<const glm::mat4> jointMatrices) {
    const scene::Node& n = scene_.nodes[index(node)];
    if (n.skin < 0) throw std::invalid_argument("node " + std::to_string(node) + " has no skinned mesh");
    const size_t joints = scene_.skins[static_cast<size_t>(n.skin)].joints.size();
    if (jointMatrices.size() != joints)
        throw std::invalid_argument("node " + std::to_string(node) + ": " + std::to_string(jointMatrices.size()) +
                                    " joint matrices for a skin of " + std::to_string(joints));
    poses_[node].assign(jointMatrices.begin(), jointMatrices.end());
    versions_[index(node)] = ++changes_;
}

const std::vector<glm::mat4>* RenderWorld::skinPose(int node) const {
    const auto it = poses_.find(node);
    return it == poses_.end() ? nullptr : &it->second;
}

} // namespace sw::render
