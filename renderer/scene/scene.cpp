// Queries on a loaded Scene.
#include "scene.hpp"

#include <glm/common.hpp>
#include <glm/vector_relational.hpp>

#include <cstdio>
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

bool overlaps(const Bounds& a, const Bounds& b) {
    return glm::all(glm::lessThanEqual(a.min, b.max)) && glm::all(glm::lessThanEqual(b.min, a.max));
}

Bounds transformBounds(const Bounds& local, const glm::mat4& transform) {
    glm::vec3 lo(std::numeric_limits<float>::max());
    glm::vec3 hi(std::numeric_limits<float>::lowest());
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 p((corner & 1) ? local.max.x : local.min.x, (corner & 2) ? local.max.y : local.min.y,
                          (corner & 4) ? local.max.z : local.min.z);
        const glm::vec3 world = glm::vec3(transform * glm::vec4(p, 1.0f));
        lo = glm::min(lo, world);
        hi = glm::max(hi, world);
    }
    return {lo, hi};
}

Bounds Scene::worldBounds() const {
    glm::vec3 lo(std::numeric_limits<float>::max());
    glm::vec3 hi(std::numeric_limits<float>::lowest());
    bool any = false;
    forEachNodeDepthFirst(*this, [&](int index) {
        const Node& node = nodes[static_cast<std::size_t>(index)];
        if (node.mesh < 0 || static_cast<std::size_t>(node.mesh) >= meshes.size()) return false;
        for (const Primitive& primitive : meshes[static_cast<std::size_t>(node.mesh)].primitives) {
            if (primitive.vertices.empty()) continue;
            const Bounds world = transformBounds(primitive.bounds, node.world);
            lo = glm::min(lo, world.min);
            hi = glm::max(hi, world.max);
            any = true;
        }
        return false;
    });
    return any ? Bounds{lo, hi} : Bounds{};
}

glm::mat4 Transform::matrix() const {
    // T * R * S, as glTF composes them.
    glm::mat4 m = glm::mat4_cast(rotation);
    m[0] *= scale.x;
    m[1] *= scale.y;
    m[2] *= scale.z;
    m[3] = glm::vec4(translation, 1.0f);
    return m;
}

int Scene::findNode(std::string_view name) const {
    for (size_t i = 0; i < nodes.size(); ++i)
        if (nodes[i].name == name) return static_cast<int>(i);
    return -1;
}

int Scene::findAnimation(std::string_view name) const {
    for (size_t i = 0; i < animations.size(); ++i)
        if (animations[i].name == name) return static_cast<int>(i);
    return -1;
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

void printWarnings(const Scene& scene) {
    for (const std::string& warning : scene.warnings) std::fprintf(stderr, "warning: %s\n", warning.c_str());
}

} // namespace sw::scene
