#pragma once
// The blood field on the GPU: per substep, a tile-list pass, then a flux pass and a
// gather pass dispatched indirectly over the active tiles only (see docs/sims.md).
#include "blood_params.hpp"
#include "blood_surface.hpp"

#include "compute_pipeline.hpp"
#include "context.hpp"
#include "resources.hpp"

#include <memory>
#include <vector>

namespace sw::sims {

struct BloodRun {
    uint32_t substeps = 0;
    double gpuMilliseconds = 0.0; // timestamps around the substeps, summed over submissions
};

// Where landed spray adds blood: the texel under surface UV (u, v) in [0, 1).
struct BloodDepositAt {
    float u = 0.0f, v = 0.0f;
    double amount = 0.0; // blood units
};

class GpuBlood {
public:
    GpuBlood(vk::Context& context, const BloodSurface& surface, BloodStorage storage);
    ~GpuBlood();
    GpuBlood(const GpuBlood&) = delete;
    GpuBlood& operator=(const GpuBlood&) = delete;

    BloodStorage storage() const { return storage_; }
    const BloodSurface& surface() const { return surface_; }

    void setNormals(const std::vector<float>& normals); // 2 per texel
    void setAmounts(const std::vector<double>& units);  // quantised for fixed storage
    void setFixedAmounts(const std::vector<uint32_t>& steps); // fixed storage only
    void setFp32Amounts(const std::vector<float>& amounts);   // fp32 storage only

    std::vector<uint32_t> fixedAmounts();  // fixed storage only
    std::vector<float> fp32Amounts();      // fp32 storage only
    std::vector<double> amountsInUnits();

    // `frames` frames of `dt` seconds, each planSubsteps(dt) substeps, submitted in chunks.
    BloodRun advance(double dt, const BloodParams& params, uint32_t frames = 1);
    // Adds landed blood spray (particle deposits for this surface) to the field, each
    // amount quantised once: the field's total grows by exactly the sum of the quantised
    // deposits. A host round trip, between steps; returns the steps added.
    uint64_t addDeposits(const std::vector<BloodDepositAt>& deposits);

    // Tiles dispatched by the last substep.
    uint32_t activeTileCount();

private:
    void upload(const void* data, VkDeviceSize bytes, const vk::GpuBuffer& target);
    void download(void* data, VkDeviceSize bytes, const vk::GpuBuffer& source);
    void recordSubstep(VkCommandBuffer cmd);

    vk::Context& context_;
    BloodSurface surface_;
    BloodStorage storage_;
    vk::GpuBuffer amounts_, normals_, fluxes_, moving_, active_, tileList_, dispatch_;
    std::unique_ptr<vk::StorageBufferSet> set_;
    vk::Pipeline tilesPipeline_, fluxPipeline_, gatherPipeline_, markPipeline_;
    bool flagsStale_ = true;   // amounts written by the host: every tile's moving flag must be recomputed
    double markedThreshold_ = -1.0;
};

} // namespace sw::sims
