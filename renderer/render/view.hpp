#pragma once
// The camera and lights of a frame, derived from the scene: its own camera and
// KHR_lights_punctual lights when it has them, an automatic framing and a default sun otherwise.
#include "render_world.hpp"
#include "scene.hpp"
#include "shared_types.h"

namespace sw::render {

struct View {
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f}; // Vulkan clip space: depth 0..1, Y down
    glm::vec3 position{0.0f};
};

// The scene's first camera, where the world has its node, or a framing of `bounds`.
View sceneView(const RenderWorld& world, const scene::Bounds& bounds, float aspect);
// A camera the application places: a view matrix and a perspective projection.
View applicationView(const glm::mat4& view, float yfov, float aspect, float znear, float zfar);

struct FrameLighting {
    gpu::FrameUniforms frame{};   // all but the shadow bias, the blood atlas texel and the time
    gpu::LightUniforms lights{};
};

// The scene's lights where the world has their nodes (hidden ones off), or a default sun.
FrameLighting frameUniforms(const RenderWorld& world, const scene::Bounds& bounds, const View& view);

// An orthographic projection from the sun that encloses the bounds.
glm::mat4 sunViewProjection(const glm::vec3& towardsSun, const scene::Bounds& bounds);

// Conservative test of a world-space box against a view-projection's frustum.
bool boxInFrustum(const glm::mat4& viewProjection, const scene::Bounds& box);

struct PixelRect {
    int32_t x = 0, y = 0;
    uint32_t width = 0, height = 0;
};
// The pixels a box can cover on a width x height target: the bounds of its projected
// corners, or the whole target when a corner lies behind the eye. Empty when the box is
// off screen. A per-light pass draws inside it (a light's scissor rectangle).
PixelRect screenRect(const glm::mat4& viewProjection, const scene::Bounds& box, uint32_t width, uint32_t height);

} // namespace sw::render
