#pragma once
// Back-to-front order of a GpuParticles pool's alive list, on the GPU, for the alpha-blended
// billboards of ps2.0 and ps3.0: a bitonic sort of (view-depth key, alive index) pairs.
// The network is recorded for the pool's whole capacity, but each dispatch is indirect
// and takes its size from the frame's alive count (particle_sort_args.comp): a frame
// with a few hundred particles runs one block pass, one with none runs nothing.
// See docs/sims.md, "Sorted alpha and soft particles".
#include "compute_pipeline.hpp"
#include "particle_pool.hpp"

#include <array>
#include <memory>
#include <vector>

namespace sw::render {

struct SortDispatch {
    enum class Kind { Block, Step } kind;
    uint32_t k; // the sequence length merged; 0 for the first block pass (every k up to a block)
    uint32_t j; // a step's compare distance
};

// The network's dispatches for `capacity` elements, in order.
std::vector<SortDispatch> sortSchedule(uint32_t capacity);

class ParticleSort {
public:
    ParticleSort(vk::Context& context, const sims::GpuParticles& particles);
    ~ParticleSort();
    ParticleSort(const ParticleSort&) = delete;
    ParticleSort& operator=(const ParticleSort&) = delete;

    // After the pool's step, outside any render pass: order() then holds the alive list's
    // indices from the farthest particle along `forward` (unit length) to the nearest.
    void record(VkCommandBuffer cmd, std::array<float, 3> eye, std::array<float, 3> forward);
    VkBuffer order() const { return pairs_.get(); } // ParticleSortPair per alive particle
    size_t dispatchCount() const { return schedule_.size(); }

private:
    vk::Context& context_;
    const sims::GpuParticles& particles_;
    std::vector<SortDispatch> schedule_;
    vk::GpuBuffer pairs_, args_, stages_;
    std::unique_ptr<vk::StorageBufferSet> set_;
    vk::StoredPipeline argsPipeline_, blockPipeline_, stepPipeline_;
};

} // namespace sw::render
