#pragma once
// Recording the scene's meshes, as every pass that draws them does: a draw's constants
// (its matrices, its light index and sway), its material set when asked, and its vertex
// buffer, bound only when it changes. And which draws a view sees, nearest first.
#include "gpu_scene.hpp"

#include <vector>

namespace sw::render {

class DrawRecorder {
public:
    // Binds the scene's index buffer; `slot` is the frame in flight (skinned vertices).
    DrawRecorder(const GpuScene& scene, VkPipelineLayout layout, VkCommandBuffer cmd, uint32_t slot);

    void draw(const Draw& draw, bool bindMaterial, uint32_t lightIndex = 0);
    VkCommandBuffer cmd() const { return cmd_; }

private:
    const GpuScene& scene_;
    VkPipelineLayout layout_;
    VkCommandBuffer cmd_;
    uint32_t slot_;
    VkBuffer boundVertices_ = VK_NULL_HANDLE;
};

// The draws in the frustum of `viewProjection`, nearest to `eye` first, so the depth test
// rejects hidden fragments before they are shaded (lavapipe tests depth early for shaders
// that neither discard nor write depth). Hidden draws are skipped; `culled` counts the rest left out.
std::vector<const Draw*> visibleFrontToBack(const std::vector<Draw>& draws, const glm::mat4& viewProjection,
                                            const glm::vec3& eye, uint32_t& culled);

} // namespace sw::render
