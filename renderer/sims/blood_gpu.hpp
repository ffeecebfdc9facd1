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

struct BloodTotals {
    double wet = 0.0;   // units in the moving film
    double stain = 0.0; // units dried
};

struct BloodRun {
    uint32_t substeps = 0;
    double gpuMilliseconds = 0.0; // timestamps around the substeps, summed over submissions
};

// Where landed spray adds blood: the texel under surface UV (u, v) in [0, 1).
struct BloodDepositAt {
    float u = 0.0f, v = 0.0f;
    double amount = 0.0; // blood units
};

// A deposit list on the GPU (the particle pool's): `capacity` sims::gpu::BloodDeposit
// entries at `deposits`, and their count (which may exceed the capacity) as a uint at
// `countOffset` in `counts`. Entries for other surfaces are skipped.
struct BloodDepositSource {
    VkBuffer deposits = VK_NULL_HANDLE;
    VkBuffer counts = VK_NULL_HANDLE;
    VkDeviceSize countOffset = 0;
    uint32_t capacity = 0;
    int surface = 0;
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
    std::vector<double> amountsInUnits();
    std::vector<uint32_t> fixedStains();   // fixed storage only: the dried blood
    std::vector<double> stainsInUnits();
    BloodTotals totals(); // summed over the field, in units
    std::vector<uint32_t> displayTexels(); // RGBA8 per texel, as the renderer samples it (brought up to date)

    // `frames` frames of `dt` seconds, each planSubsteps(dt) substeps, submitted in chunks.
    BloodRun advance(double dt, const BloodParams& params, uint32_t frames = 1);
    // Adds landed blood spray (particle deposits for this surface) to the field, each
    // amount quantised once: the field's total grows by exactly the sum of the quantised
    // deposits. A host round trip, between steps; returns the steps added.
    uint64_t addDeposits(const std::vector<BloodDepositAt>& deposits);

    // Substeps recorded since the field was made: the next substep's number, which the
    // hashed rounding draws on. A CPU model run from this field's start counts from 0 too.
    uint32_t substepsRecorded() const { return substepsRecorded_; }

    // Tiles dispatched by the last substep.
    uint32_t activeTileCount();

    // In a frame's command buffer (outside a render pass), for a renderer that draws the
    // field: the same work as advance() for one frame, with no timer and no wait.
    void recordFrame(VkCommandBuffer cmd, double dt, const BloodParams& params);
    // Adds the landed spray of `source` on the GPU (fixed storage): each deposit is
    // quantised as addDeposits does and added with a saturating atomic, so the field is
    // the same as addDeposits would make it, with no host round trip. The caller clears
    // the source's count afterwards (GpuParticles::recordClearDeposits).
    void recordDeposits(VkCommandBuffer cmd, const BloodDepositSource& source, const BloodParams& params);
    // Brings the display up to date (the tiles that changed since the last copy) and copies
    // it into displayImage(), which must be in TRANSFER_DST_OPTIMAL: the frame graph puts it
    // there (a pass that declares it a transfer destination) and back for the film to sample.
    void recordDisplayCopy(VkCommandBuffer cmd);
    // Drying alone, `dt` seconds of it in one pass, with no flow: for a field whose blood
    // has stopped (the flow's substeps would find no tile to move). Drying composes, so one
    // pass over a long interval dries as much as a pass per frame would, to the rounding.
    // Returns false, recording nothing, when the rate and `dt` dry nothing (a rate of 0).
    bool recordDryingFrame(VkCommandBuffer cmd, double dt, const BloodParams& params);
    // After a frame's work: the last substep's count of active tiles (0: no blood can move)
    // and the last drying pass's count of wet tiles (0: nothing left to dry) into
    // host-visible entry `slot` (below kActivitySlots), and, once the caller knows that
    // frame finished (its frame ring's fence), activityAt(slot) reads them back.
    static constexpr uint32_t kActivitySlots = 8;
    void recordActivity(VkCommandBuffer cmd, uint32_t slot);
    struct Activity {
        uint32_t movingTiles = 0;
        uint32_t wetTiles = 0;
    };
    Activity activityAt(uint32_t slot) const;
    // RGBA8 UNORM, the field's size: r the wet film's coverage, g the stain's
    // (SW_BLOOD_DISPLAY_*); created in SHADER_READ_ONLY_OPTIMAL, its history() says where
    // the frame graph left it since.
    vk::GpuImage& displayImage() { return displayImage_; }

private:
    void upload(const void* data, VkDeviceSize bytes, const vk::GpuBuffer& target);
    void download(void* data, VkDeviceSize bytes, const vk::GpuBuffer& source);
    void recordSubstep(VkCommandBuffer cmd);
    void bind(VkCommandBuffer cmd, const gpu::BloodPushConstants& push) const;
    bool needsMark(double threshold) const;
    void marked(double threshold);
    std::vector<double> unitsIn(const vk::GpuBuffer& field);
    void recordMark(VkCommandBuffer cmd);
    void recordDrying(VkCommandBuffer cmd);
    void recordFrameListPass(VkCommandBuffer cmd, VkPipeline lister, VkPipeline pass);
    // The display of the tiles whose amounts changed since it was last written.
    void recordDisplayUpdate(VkCommandBuffer cmd);
    void recordFrameWork(VkCommandBuffer cmd, uint32_t substeps, bool dry);
    void recordFrameInto(VkCommandBuffer cmd, const BloodParams& params, double speedTimesDt, uint32_t substeps,
                         uint32_t dryFraction);

    vk::Context& context_;
    BloodSurface surface_;
    BloodStorage storage_;
    vk::GpuBuffer amounts_, normals_, fluxes_, moving_, active_, tileList_, dispatch_;
    vk::GpuBuffer stains_, wet_, frameList_, frameDispatch_, display_, deposits_, dirty_;
    vk::GpuBuffer seamSlots_, seamSides_, tileSeams_; // the edge table (seam_table.hpp)
    vk::GpuBuffer wetTileCount_; // the last drying pass's list length
    vk::GpuBuffer activity_;     // host-visible, an Activity per slot
    vk::GpuImage displayImage_;
    std::unique_ptr<vk::StorageBufferSet> set_;
    vk::StoredPipeline tilesPipeline_, fluxPipeline_, gatherPipeline_, markPipeline_;
    vk::StoredPipeline wetTilesPipeline_, dirtyTilesPipeline_, dryPipeline_, displayPipeline_;
    vk::StoredPipeline depositPipeline_, depositFlagsPipeline_; // fixed storage only
    bool flagsStale_ = true;   // amounts written by the host: every tile's moving flag must be recomputed
    double markedThreshold_ = -1.0;
    uint32_t substepsRecorded_ = 0;
};

} // namespace sw::sims
