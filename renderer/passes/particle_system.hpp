#pragma once
// A particle pool and its billboards in a frame: the compute pass "particles" steps the
// pool with the frame's emitters, then sorts (ps2.0, ps3.0) and expands the alive list for the
// view; the billboards are one blended draw of the transparent pass. A blood field in the
// same frame takes the step's deposits (takeDeposits) in a pass of its own.
#include "frame_state.hpp"
#include "particle_pass.hpp"
#include "pipelines.hpp"

#include "particle_pool.hpp"

namespace sw::render {

class ParticleSystem {
public:
    // `name` names its pass and its buffers in the frame ("particles", "particle counters"):
    // each system in one renderer needs its own.
    ParticleSystem(vk::Context& context, ShaderLibrary& shaders, tiers::Tier tier, const TargetFormats& formats,
                   uint32_t capacity, uint32_t framesInFlight, std::string name = "particles");

    sims::GpuParticles& pool() { return pool_; }
    ParticlePass& billboards() { return pass_; }
    // Steps the pool by `seconds` with `emitters`, then draws what is alive.
    void declare(FrameState& frame, std::vector<sims::gpu::ParticleEmitter> emitters, float seconds);
    // In a pass declared after declare(): the deposits this frame's step left, which the
    // pass takes (reads) and must clear (recordClearDeposits) before the next step.
    sims::BloodDepositSource takeDeposits(graph::PassBuilder& pass);

private:
    sims::GpuParticles pool_;
    ParticlePass pass_;
    // The buffers other passes share, as the frame leaves them.
    std::string name_;
    vk::ResourceHistory countersHistory_, depositsHistory_, emittersHistory_;
    graph::BufferRef counters_, deposits_;
    uint64_t declaredIn_ = 0; // GraphBuilder::serial() of the frame the refs above belong to
};

} // namespace sw::render
