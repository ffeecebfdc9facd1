#pragma once
// The descriptor set layouts and pipeline layout that every scene pipeline shares
// (see shaders/include/bindings.glsl).
#include "context.hpp"

namespace sw::render {

struct SceneLayouts {
    vk::DescriptorSetLayout frame;    // set 0: frame uniforms, shadow map, lights, normalization cube, light volume
    vk::DescriptorSetLayout material; // set 1: material uniforms, base colour, normal, emissive
    vk::PipelineLayout pipeline;      // both sets + DrawConstants push constants

    explicit SceneLayouts(const vk::Device& device);
};

} // namespace sw::render
