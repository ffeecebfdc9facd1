#pragma once
// The descriptor set layouts and pipeline layout that every scene pipeline shares
// (see shaders/include/bindings.glsl), from the context's store.
#include "context.hpp"

namespace sw::render {

struct SceneLayouts {
    vk::StoredSetLayout frame;    // set 0: frame uniforms, shadow map, lights, normalization cube, light volume
    vk::StoredSetLayout material; // set 1: material uniforms, base colour, normal, emissive
    vk::StoredPipelineLayout pipeline; // both sets + DrawConstants push constants

    explicit SceneLayouts(vk::Context& context);
};

} // namespace sw::render
