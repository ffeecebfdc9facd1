// Queries on a loaded Scene.
#include "scene.hpp"

#include <glm/common.hpp>

#include <limits>

namespace sw::scene {
namespace {

// Visits the default scene depth-first, children in file order. The loader has
// proven the hierarchy acyclic; the explicit stack keeps deep chains off ours.
template <typename Visit>
void forEachNodeDepthFirst(const Scene& scene, Visit&& visit) {
    std::vector<int> pending(scene.roots.rbegin(), scene.roots.rend());
    while (!pending.empty()) {
        const int index = pending.back();
        pending.pop_back();
        if (index < 0 || static_cast<std::size_t>(index) >= scene.nodes.size()) continue;
        if (visit(index)) return;
        const auto& children = scene.nodes[static_cast<std::size_t>(index)].children;
        pending.insert(pending.end(), children.rbegin(), children.rend());
    }
}

} // namespace

Bounds Scene::worldBounds() const {
    glm::vec3 lo(std::numeric_limits<float>::max());
    glm::vec3 hi(std::numeric_limits<float>::lowest());
    bool any = false;
    forEachNodeDepthFirst(*this, [&](int index) {
        const Node& node = nodes[static_cast<std::size_t>(index)];
        if (node.mesh < 0 || static_cast<std::size_t>(node.mesh) >= meshes.size()) return false;
        for (const Primitive& primitive : meshes[static_cast<std::size_t>(node.mesh)].primitives) {
            if (primitive.vertices.empty()) continue;
            // The eight corners of the local box, transformed: exact for the box, a
            // conservative bound for the mesh.
            for (int corner = 0; corner < 8; ++corner) {
                const glm::vec3 local((corner & 1) ? primitive.bounds.max.x : primitive.bounds.min.x,
                                      (corner & 2) ? primitive.bounds.max.y : primitive.bounds.min.y,
                                      (corner & 4) ? primitive.bounds.max.z : primitive.bounds.min.z);
                const glm::vec3 world = glm::vec3(node.world * glm::vec4(local, 1.0f));
                lo = glm::min(lo, world);
                hi = glm::max(hi, world);
                any = true;
            }
        }
        return false;
    });
    return any ? Bounds{lo, hi} : Bounds{};
}

std::optional<int> Scene::firstCameraNode() const {
    std::optional<int> found;
    forEachNodeDepthFirst(*this, [&](int index) {
        if (nodes[static_cast<std::size_t>(index)].camera < 0) return false;
        found = index;
        return true;
    });
    return found;
}

} // namespace sw::scene
