#pragma once
// Evaluating what the loader checked: an animation sampler's value at a time, a pose
// (every node's local transform) to world matrices, and linear-blend skinning on the CPU.
#include "scene.hpp"

#include <span>

namespace sw::scene {

// The sampler's value at `time`, clamped to its first and last keys. LINEAR rotations
// are slerped (the shorter way) and CUBICSPLINE rotations normalised, as glTF asks.
glm::vec4 sampleAnimation(const AnimationSampler& sampler, float time, AnimationPath path);

// Every node's local transform as loaded.
std::vector<Transform> restPose(const Scene& scene);

// Writes the animation's channels at `time` into `pose` (one Transform per node).
void applyAnimation(const Animation& animation, float time, std::vector<Transform>& pose);

// World matrices for a pose; nodes the file gave as a matrix keep it.
std::vector<glm::mat4> nodeWorlds(const Scene& scene, std::span<const Transform> pose);

// Per joint: its world matrix times its inverse bind matrix, so a bind-pose vertex
// lands where the posed skeleton puts it, in world space.
std::vector<glm::mat4> jointMatrices(const Skin& skin, std::span<const glm::mat4> worlds);

// Linear-blend skinning of a skinned primitive into `out` (world space, same vertex
// count): positions and normals blended by weight, tangents likewise, uv copied.
void skinPrimitive(const Primitive& primitive, std::span<const glm::mat4> joints, std::span<Vertex> out);

} // namespace sw::scene
