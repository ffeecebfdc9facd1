#pragma once
// Draws a GpuParticles pool as camera-facing billboards with one indirect draw.
// Two calls per frame, after the pool's step:
//   recordPrepare(cmd)  outside any render pass: expands the alive list into instances;
//   recordDraw(cmd,...) inside an already-begun dynamic-rendering pass whose formats
//                       were given at construction, after the opaque geometry.
// Blending: colours are premultiplied. ps3.0 blends ONE, ONE_MINUS_SRC_ALPHA (additive
// effects carry alpha 0, so both kinds share one pipeline); ps1.1 and ps2.0 blend
// ONE, ONE: everything adds, unsorted. Depth is tested, never written.
#include "shader_library.hpp"

#include "compute_pipeline.hpp"
#include "particle_pool.hpp"

#include <array>
#include <memory>

namespace sw::render {

struct ParticleCamera {
    std::array<float, 16> viewProjection{}; // column-major, as glm::mat4's memory
    std::array<float, 3> right{1, 0, 0};    // world space, unit length
    std::array<float, 3> up{0, 1, 0};
};

class ParticlePass {
public:
    ParticlePass(vk::Context& context, ShaderLibrary& shaders, tiers::Tier tier, VkFormat colorFormat,
                 VkFormat depthFormat, const sims::GpuParticles& particles);
    ~ParticlePass();
    ParticlePass(const ParticlePass&) = delete;
    ParticlePass& operator=(const ParticlePass&) = delete;

    void recordPrepare(VkCommandBuffer cmd);
    // Sets no viewport or scissor: the pass's own (dynamic state) are used.
    void recordDraw(VkCommandBuffer cmd, const ParticleCamera& camera);

private:
    vk::Context& context_;
    const sims::GpuParticles& particles_;
    vk::GpuBuffer instances_, corners_;
    std::unique_ptr<vk::StorageBufferSet> expandSet_;
    vk::Pipeline expandPipeline_;
    vk::PipelineLayout drawLayout_;
    vk::Pipeline drawPipeline_;
};

} // namespace sw::render
