#pragma once
// Draws a GpuParticles pool as camera-facing billboards with one indirect draw.
// Two calls per frame, after the pool's step:
//   recordPrepare(cmd, camera)  outside any render pass: sorts the alive list back to front,
//                               then expands it into instances;
//   recordDraw(cmd, slot, camera, depth) inside an already-begun dynamic-rendering pass whose
//                               formats were given at construction, after the opaque geometry
//                               (the transparent pass, particle_system.hpp).
// Blending: colours are premultiplied, blended ONE, ONE_MINUS_SRC_ALPHA in sorted order at
// every tier (additive effects carry alpha 0, so both kinds share one pipeline). ps2.0
// and ps3.0 also fade each billboard where it nears the scene's depth (soft particles), so
// they need the scene depth readable (readsSceneDepth()); at ps1.1 the quad's edge shows
// where it cuts the scene. Depth is tested, never written.
#include "particle_sort.hpp"
#include "frame_state.hpp"
#include "shader_library.hpp"
#include "single_set.hpp"
#include "view.hpp"

#include "compute_pipeline.hpp"
#include "particle_pool.hpp"

#include <array>
#include <memory>

namespace sw::render {

struct ParticleCamera {
    std::array<float, 16> viewProjection{}; // column-major, as glm::mat4's memory
    std::array<float, 3> right{1, 0, 0};    // world space, unit length
    std::array<float, 3> up{0, 1, 0};
    // For the sort: the eye and the view direction (unit length), world space.
    std::array<float, 3> eye{0, 0, 0};
    std::array<float, 3> forward{0, 0, 1};
    // The projection's (P22, P32, P23, P33) (column, row): a depth-buffer value d is at the view
    // distance (d P33 - P32) / (d P23 - P22), for perspective and orthographic projections alike.
    std::array<float, 4> depthFromNdc{-1, 0, 0, 1}; // clip space as the view: distance = d
};

// The billboards' camera: the view's matrices, its right, up and forward, its eye.
ParticleCamera particleCameraFor(const View& view);

// How far in front of the scene a billboard starts to fade (metres, ps2.0 and ps3.0): the width of
// the soft edge where smoke or spray meets a wall.
inline constexpr float kSoftParticleFadeDistance = 0.3f;

class ParticlePass {
public:
    ParticlePass(vk::Context& context, ShaderLibrary& shaders, tiers::Tier tier, VkFormat colorFormat,
                 VkFormat depthFormat, const sims::GpuParticles& particles, uint32_t framesInFlight = 1);
    ~ParticlePass();
    ParticlePass(const ParticlePass&) = delete;
    ParticlePass& operator=(const ParticlePass&) = delete;

    void recordPrepare(VkCommandBuffer cmd, const ParticleCamera& camera);
    // Sets no viewport or scissor: the pass's own (dynamic state) are used. `depth` is the
    // scene depth bound (read-only) to the pass; it must have a view when readsSceneDepth().
    // `slot` is the frame in flight (its own copy of the depth's descriptor set).
    void recordDraw(VkCommandBuffer cmd, uint32_t slot, const ParticleCamera& camera, const SampledDepth& depth = {});
    bool readsSceneDepth() const { return soft_; }
    // The billboards in draw order, as the expand wrote them (tests read it back).
    VkBuffer instanceBuffer() const { return instances_.get(); }
    vk::GpuBuffer& instances() { return instances_; }

private:
    vk::Context& context_;
    const sims::GpuParticles& particles_;
    bool soft_;                          // ps2.0, ps3.0: fades into the scene's depth
    std::unique_ptr<ParticleSort> sort_;
    vk::GpuBuffer instances_, corners_;
    std::unique_ptr<vk::StorageBufferSet> expandSet_;
    vk::StoredPipeline expandPipeline_;
    vk::SingleSet drawSet_; // the scene depth (ps3.0) and the push constants
    vk::Sampler depthSampler_;
    vk::StoredPipeline drawPipeline_;
};

} // namespace sw::render
