#pragma once
// What the scene's passes share, owned by the SceneRenderer: the scene on the GPU, its
// layouts and pipelines, set 0 of each frame in flight, the target formats and the tier.
#include "frame_uniforms.hpp"
#include "gpu_scene.hpp"
#include "pipelines.hpp"

namespace sw::render {

struct ScenePassContext {
    vk::Context& context;
    ShaderLibrary& shaders;
    const GpuScene& scene;
    const SceneLayouts& layouts;
    ScenePipelines& pipelines;
    const FrameUniformRing& uniforms;
    TargetFormats formats;
    tiers::Tier tier;
    uint32_t framesInFlight;
};

} // namespace sw::render
