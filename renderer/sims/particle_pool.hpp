#pragma once
// The GPU particle pool: a fixed number of slots, a dead list and two alive lists with
// atomic counters. A step is four dispatches: begin (one thread: emission = min(requested,
// dead), the simulate pass's indirect arguments), emit, simulate (indirect, over the
// alive list), finish (one thread, after every simulate workgroup: the draw arguments).
// See docs/sims.md, "Particles".
#include "blood_gpu.hpp"
#include "sims/particle_shared.h"
#include "sims/sims_shared.h"

#include "compute_pipeline.hpp"
#include "context.hpp"
#include "resources.hpp"

#include <cstddef>
#include <functional>
#include <memory>
#include <vector>

namespace sw::sims {

// The pool's sizes that are rules rather than tuning: one table.
struct ParticleLimits {
    static constexpr uint32_t maxEmitters = SW_PARTICLE_MAX_EMITTERS;
    static constexpr uint32_t maxBoxes = 1024;          // the level's boxes, one storage buffer
    static constexpr uint32_t stepsPerSubmission = 256; // long runs split so one submission stays short
    static constexpr uint32_t defaultDepositCapacity = SW_BLOOD_MAX_DEPOSITS; // what a blood field takes in a step
};

struct ParticleRun {
    uint32_t steps = 0;
    double gpuMilliseconds = 0.0; // timestamps around the steps, summed over submissions
};

// The emitter table for step `step` (0-based within one advance call); each entry's
// `requested` says how many particles it asks for; the pool fills `firstRequest`.
using EmitterSchedule = std::function<std::vector<gpu::ParticleEmitter>(uint32_t step)>;

class GpuParticles {
public:
    GpuParticles(vk::Context& context, uint32_t capacity,
                 uint32_t depositCapacity = ParticleLimits::defaultDepositCapacity);
    ~GpuParticles();
    GpuParticles(const GpuParticles&) = delete;
    GpuParticles& operator=(const GpuParticles&) = delete;

    uint32_t capacity() const { return capacity_; }
    uint32_t depositCapacity() const { return depositCapacity_; }

    void reset(); // every slot dead, counts zero
    void setBoxes(const std::vector<gpu::ParticleBox>& boxes);

    // Records one step into `cmd` (outside any render pass). Consecutive steps may share
    // one command buffer; each ends with a barrier, so the results are readable by
    // compute, transfer and indirect reads recorded after it.
    void recordStep(VkCommandBuffer cmd, std::vector<gpu::ParticleEmitter> emitters, float dt);
    // `steps` steps of `dt` seconds, submitted and waited for.
    ParticleRun advance(uint32_t steps, float dt, const EmitterSchedule& schedule);

    // Read back (waits for the device).
    gpu::ParticleCounters counters();
    std::vector<gpu::Particle> aliveParticles(); // in alive-list order
    std::vector<gpu::BloodDeposit> deposits();   // written since the last clearDeposits
    void clearDeposits();
    // The same in a frame's command buffer, after the blood field took the deposits
    // (GpuBlood::recordDeposits with depositSource()).
    void recordClearDeposits(VkCommandBuffer cmd);

    // For the rendering passes: the alive list the last step wrote is at
    // aliveListOffset() in aliveBuffer(); the counters hold the draw arguments at
    // SW_PARTICLE_DRAW_ARGS_OFFSET and a dispatch over that list at SW_PARTICLE_NEXT_ARGS_OFFSET.
    VkBuffer particleBuffer() const { return particles_.get(); }
    VkBuffer aliveBuffer() const { return alive_.get(); }
    VkDeviceSize aliveListOffset() const { return VkDeviceSize{current_} * capacity_ * sizeof(uint32_t); }
    uint32_t currentList() const { return current_; }
    VkBuffer countersBuffer() const { return counters_.get(); }
    VkBuffer emitterBuffer() const { return emitters_.get(); }
    VkBuffer depositBuffer() const { return deposits_.get(); }
    // The deposit list and its count, as the blood field's deposit pass reads them; only
    // the deposits for `surface` are taken.
    BloodDepositSource depositSource(int surface) const {
        return {deposits_.get(), counters_.get(), offsetof(gpu::ParticleCounters, deposits), depositCapacity_, surface};
    }

private:
    gpu::ParticlePushConstants push(float dt, uint32_t requested, uint32_t emitterCount) const;
    void download(void* data, VkDeviceSize offset, VkDeviceSize bytes, const vk::GpuBuffer& source);

    vk::Context& context_;
    uint32_t capacity_;
    uint32_t depositCapacity_;
    uint32_t boxCount_ = 0;
    uint32_t current_ = 0; // the alive list the next step reads
    vk::GpuBuffer particles_, dead_, alive_, counters_, emitters_, boxes_, deposits_;
    std::unique_ptr<vk::StorageBufferSet> set_;
    vk::StoredPipeline initPipeline_, beginPipeline_, emitPipeline_, simulatePipeline_, finishPipeline_;
};

// The emitter table entries' `firstRequest` from their `requested`; returns the total.
uint32_t assignRequestRanges(std::vector<gpu::ParticleEmitter>& emitters);

} // namespace sw::sims
