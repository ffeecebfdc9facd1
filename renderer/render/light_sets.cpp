#include "light_sets.hpp"

#include <glm/glm.hpp>

namespace sw::render {

float lightReach(const gpu::PointLight& light) { return 0.5f / light.passParams.w; }

uint32_t lightMaskFor(const gpu::LightUniforms& frame, const scene::Bounds& box) {
    uint32_t mask = 0;
    const auto count = static_cast<uint32_t>(frame.lightCount.x);
    for (uint32_t i = 0; i < count; ++i) {
        const gpu::PointLight& light = frame.pointLights[i];
        const glm::vec3 center(light.positionRange);
        const float reach = lightReach(light);
        const glm::vec3 nearest = glm::clamp(center, box.min, box.max);
        if (glm::dot(nearest - center, nearest - center) <= reach * reach) mask |= 1u << i;
    }
    return mask;
}

uint32_t spotLightsMask(const gpu::LightUniforms& frame) {
    uint32_t mask = 0;
    const auto count = static_cast<uint32_t>(frame.lightCount.x);
    // A point light's cone cosine is -2 (view.cpp): below any real cone's.
    for (uint32_t i = 0; i < count; ++i)
        if (frame.pointLights[i].directionCone.w > -1.5f) mask |= 1u << i;
    return mask;
}

uint32_t allLightsMask(const gpu::LightUniforms& frame) {
    return (1u << static_cast<uint32_t>(frame.lightCount.x)) - 1u;
}

std::array<gpu::LightUniforms, kLightSubsetCount> lightSubsets(const gpu::LightUniforms& frame) {
    std::array<gpu::LightUniforms, kLightSubsetCount> blocks{};
    const auto count = static_cast<uint32_t>(frame.lightCount.x);
    const auto perPixel = static_cast<uint32_t>(frame.lightCount.y);
    for (uint32_t mask = 0; mask < kLightSubsetCount; ++mask) {
        gpu::LightUniforms& block = blocks[mask];
        uint32_t used = 0, usedPerPixel = 0;
        for (uint32_t i = 0; i < count; ++i) {
            if (!(mask & (1u << i))) continue;
            block.pointLights[used++] = frame.pointLights[i];
            if (i < perPixel) usedPerPixel++;
        }
        block.lightCount = glm::vec4(static_cast<float>(used), static_cast<float>(usedPerPixel), 0.0f, 0.0f);
    }
    return blocks;
}

} // namespace sw::render
