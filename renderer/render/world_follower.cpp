#include "world_follower.hpp"

namespace sw::render {

bool WorldFollower::follow(GpuScene& scene) {
    bool changed = false;
    for (size_t node = 0; node < seen_.size(); ++node) {
        const int index = static_cast<int>(node);
        if (world_.nodeVersion(index) == seen_[node]) continue;
        seen_[node] = world_.nodeVersion(index);
        changed = true;
        if (const auto* pose = world_.skinPose(index)) scene.setSkinPose(index, *pose);
        scene.setNodeWorld(index, world_.nodeWorld(index));
        scene.setNodeVisible(index, world_.visible(index));
    }
    return changed;
}

View WorldFollower::view(const GpuScene& scene, VkExtent2D extent) const {
    const float aspect = static_cast<float>(extent.width) / static_cast<float>(extent.height);
    if (const auto& camera = world_.camera())
        return applicationView(camera->view, camera->yfov, aspect, camera->znear, camera->zfar);
    return sceneView(world_, scene.bounds(), aspect);
}

double WorldFollower::nextFrameTime() {
    const double time = world_.time().value_or(static_cast<double>(framesDeclared_) / 60.0);
    ++framesDeclared_;
    return time;
}

} // namespace sw::render
