#include "draw_recorder.hpp"

#include "scene_bindings.h"
#include "view.hpp"

#include <algorithm>

namespace sw::render {

DrawRecorder::DrawRecorder(const GpuScene& scene, VkPipelineLayout layout, VkCommandBuffer cmd, uint32_t slot)
    : scene_(scene), layout_(layout), cmd_(cmd), slot_(slot) {
    vkCmdBindIndexBuffer(cmd, scene.indexBuffer(), 0, VK_INDEX_TYPE_UINT32);
}

void DrawRecorder::draw(const Draw& draw, bool bindMaterial, uint32_t lightIndex) {
    gpu::DrawConstants constants{};
    constants.model = draw.world;
    const glm::mat3 normal = glm::transpose(glm::inverse(glm::mat3(draw.world)));
    for (int c = 0; c < 3; ++c) constants.normalColumns[c] = glm::vec4(normal[c], 0.0f);
    constants.lightIndex = glm::vec4(static_cast<float>(lightIndex), draw.swayAmplitude, 0.0f, 0.0f);
    vkCmdPushConstants(cmd_, layout_, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof constants,
                       &constants);
    if (bindMaterial) {
        const VkDescriptorSet set = scene_.materialSet(draw.material);
        vkCmdBindDescriptorSets(cmd_, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, SW_SET_MATERIAL, 1, &set, 0, nullptr);
    }
    // Static draws share the scene's vertex buffer; skinned ones read this frame's dynamic one.
    const VkBuffer vertices = scene_.vertexBufferFor(draw, slot_);
    if (vertices != boundVertices_) {
        const VkDeviceSize offset = 0;
        vkCmdBindVertexBuffers(cmd_, 0, 1, &vertices, &offset);
        boundVertices_ = vertices;
    }
    vkCmdDrawIndexed(cmd_, draw.indexCount, 1, draw.firstIndex, scene_.vertexOffsetFor(draw), 0);
}

std::vector<const Draw*> visibleFrontToBack(const std::vector<Draw>& draws, const glm::mat4& viewProjection,
                                            const glm::vec3& eye, uint32_t& culled) {
    std::vector<const Draw*> visible;
    for (const Draw& draw : draws) {
        if (!draw.visible) continue;
        if (boxInFrustum(viewProjection, draw.worldBounds)) visible.push_back(&draw);
        else culled++;
    }
    const auto distance2 = [&](const Draw* draw) {
        const glm::vec3 nearest = glm::clamp(eye, draw->worldBounds.min, draw->worldBounds.max);
        return glm::dot(nearest - eye, nearest - eye);
    };
    std::stable_sort(visible.begin(), visible.end(),
                     [&](const Draw* a, const Draw* b) { return distance2(a) < distance2(b); });
    return visible;
}

} // namespace sw::render
