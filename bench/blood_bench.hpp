#pragma once
// `swbench blood`: the blood field's cost and error for a list of settings.
#include "blood_params.hpp"
#include "blood_surface.hpp"

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace sw::vk { class Context; }

namespace sw::bench {

struct BloodSetting {
    uint32_t grid = 256; // square grid side in texels
    sims::BloodStorage storage = sims::BloodStorage::Fixed32;
    uint32_t steps = 20;  // substeps of the CFL step each
    double wetFraction = 0.01;
    double threshold = 0.0;
    bool reference = true; // run the double reference for l1_vs_reference
    sims::BloodRounding rounding = sims::BloodRounding::Hashed; // fixed32 only
    // A row at each of these step counts of one run (ascending, the last is `steps`);
    // empty: one row at `steps`.
    std::vector<uint32_t> checkpoints;
    bool cpuModel = false; // fixed32: run the CPU mirror alongside, for equals_cpu_model
};

struct BloodResult {
    uint32_t steps = 0; // this row's step count
    double dt = 0.0;
    double msPerStep = 0.0; // over the steps since the previous row of the run
    double massDriftRel = 0.0;
    double minValue = 0.0;
    double l1VsReference = 0.0; // NaN when the reference was not run
    double maxAbsError = 0.0;   // the largest texel's error against the reference, in units; NaN without one
    std::optional<bool> equalsCpuModel; // fixed32 with cpuModel: the GPU field equals the mirror bit for bit
};

// The double reference's field after a given number of steps, computed once per start
// and threshold and shared by every storage's rows: the reference is the costly part of
// a 100,000-step row.
class BloodReferences {
public:
    const std::vector<double>& at(const sims::BloodSurface& surface, const std::vector<double>& start,
                                  const sims::BloodParams& params, double dt, uint32_t steps);

private:
    struct Run {
        uint32_t width = 0, height = 0;
        double threshold = 0.0, dt = 0.0;
        std::vector<double> start, amounts;
        uint32_t steps = 0;
        std::map<uint32_t, std::vector<double>> kept; // by step count
    };
    std::vector<Run> runs_;
};

// quick: a handful of small settings for CI; otherwise the table in docs/sims.md.
std::vector<BloodSetting> bloodSettings(bool quick);
// One result per checkpoint of the setting (one when it has none).
std::vector<BloodResult> runBloodSetting(vk::Context& context, const BloodSetting& setting, BloodReferences& references);
std::string bloodJson(const BloodSetting& setting, const BloodResult& result);
std::string bloodTableHeader();
std::string bloodTableRow(const BloodSetting& setting, const BloodResult& result);

} // namespace sw::bench
