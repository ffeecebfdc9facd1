#pragma once
// What the application shows, owned by it and read by every renderer each frame: where
// each node of the scene is (its draws and its light follow it, and so do its children),
// which nodes are hidden, the skinned nodes' poses, the camera and the time. A renderer
// made later (a tier switch) starts from the world as it is.
#include "scene.hpp"

#include <map>
#include <optional>
#include <span>
#include <vector>

namespace sw::render {

struct WorldCamera {
    glm::mat4 view{1.0f};
    float yfov = 0.785f;
    float znear = 0.1f;
    float zfar = 100.0f;
};

class RenderWorld {
public:
    explicit RenderWorld(const scene::Scene& scene);

    const scene::Scene& scene() const { return scene_; }

    // Places a node; its descendants go with it, each where the scene puts it relative to its
    // parent (a descendant placed on its own keeps that place until an ancestor moves).
    void setNodeWorld(int node, const glm::mat4& world);
    const glm::mat4& nodeWorld(int node) const { return worlds_.at(index(node)); }
    // A hidden node, and everything below it, is neither drawn nor casts a shadow, and its
    // light is off.
    void setVisible(int node, bool visible);
    bool visible(int node) const { return shown_.at(index(node)) != 0; } // as drawn: it and its ancestors shown
    // One world-space matrix per joint of the node's skin (scene::jointMatrices).
    void setSkinPose(int node, std::span<const glm::mat4> jointMatrices);
    const std::vector<glm::mat4>* skinPose(int node) const;

    // Without a camera, a renderer uses the scene's own or frames its bounds.
    void setCamera(const WorldCamera& camera) { camera_ = camera; }
    const std::optional<WorldCamera>& camera() const { return camera_; }
    // The time (seconds) swaying vertices follow; without one, 1/60 s per frame a renderer declares.
    void setTime(double seconds) { time_ = seconds; }
    std::optional<double> time() const { return time_; }

    // Changes whenever the node moves, is shown or hidden, or is posed: a renderer redoes
    // what it derived from the node (its draws' bounds, the shadows) only then.
    uint64_t nodeVersion(int node) const { return versions_.at(index(node)); }
    size_t nodeCount() const { return worlds_.size(); }

private:
    size_t index(int node) const;
    void place(int node, const glm::mat4& world);
    void show(int node, bool ancestorsShown); // the node's and its descendants' visibility as drawn

    const scene::Scene& scene_;
    std::vector<glm::mat4> worlds_;
    std::vector<uint8_t> visible_; // as the application set it
    std::vector<uint8_t> shown_;   // as drawn
    std::vector<uint64_t> versions_;
    std::map<int, std::vector<glm::mat4>> poses_;
    std::optional<WorldCamera> camera_;
    std::optional<double> time_;
    uint64_t changes_ = 0;
};

} // namespace sw::render
