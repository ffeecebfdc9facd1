#pragma once
// Nodes, cameras and lights: references checked, the hierarchy proven to be a
// forest (one parent per node, no cycles), world matrices computed, default scene chosen.
#include "load_context.hpp"

namespace sw::scene::detail {

std::vector<Camera> convertCameras(const LoadContext& context);
std::vector<Light> convertLights(const LoadContext& context);

// Fills scene.nodes (with world matrices) and scene.roots. Needs scene.meshes,
// scene.cameras and scene.lights to check references against.
void convertNodeHierarchy(const LoadContext& context, Scene& scene);

} // namespace sw::scene::detail
