#include "blood_bench.hpp"

#include "json_line.hpp"

#include "blood_gpu.hpp"
#include "blood_scenes.hpp"
#include "blood_scheme.hpp"
#include "field_stats.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

namespace sw::bench {

using namespace sims;

std::vector<BloodSetting> bloodSettings(bool quick) {
    std::vector<BloodSetting> settings;
    const BloodStorage storages[] = {BloodStorage::Fixed32, BloodStorage::Fp32, BloodStorage::Fp16};
    if (quick) {
        for (BloodStorage storage : storages)
            for (double wet : {0.1, 1.0}) settings.push_back({64, storage, 200, wet, 0.0, true});
        return settings;
    }
    // Accuracy on the spec's 128^2 field: drift after 1k and 100k steps, and the
    // reference error with the stop threshold off and on.
    for (BloodStorage storage : storages) {
        settings.push_back({128, storage, 1000, 0.25, 0.0, true});
        settings.push_back({128, storage, 1000, 0.25, 0.05, true});
        // fp16 is off by 1e-3 within 1000 steps already: 100k more would say nothing new.
        if (storage != BloodStorage::Fp16) settings.push_back({128, storage, 100000, 0.25, 0.0, true});
    }
    // Cost against grid size and wet area.
    for (uint32_t grid : {256u, 512u, 1024u, 2048u})
        for (double wet : {0.01, 0.1, 1.0})
            for (BloodStorage storage : storages) settings.push_back({grid, storage, grid >= 2048 ? 10u : 20u, wet, 0.0, true});
    return settings;
}

BloodResult runBloodSetting(vk::Context& context, const BloodSetting& setting) {
    const BloodSurface surface = scenes::noisySurface(setting.grid, setting.grid, 1.0f);
    BloodParams params;
    params.threshold = setting.threshold;
    BloodResult result;
    result.dt = cflStep(params.speed);

    GpuBlood blood(context, surface, setting.storage);
    blood.setAmounts(scenes::blob(surface, setting.wetFraction, 1.0));
    const std::vector<double> start = blood.amountsInUnits(); // after quantisation: both start equal
    const double massBefore = setting.storage == BloodStorage::Fixed32 ? totalMass(blood.fixedAmounts()) : totalMass(start);
    const BloodRun run = blood.advance(result.dt, params, setting.steps);
    result.msPerStep = run.gpuMilliseconds / std::max(1u, run.substeps);

    const std::vector<double> end = blood.amountsInUnits();
    const double massAfter = setting.storage == BloodStorage::Fixed32 ? totalMass(blood.fixedAmounts()) : totalMass(end);
    result.massDriftRel = (massAfter - massBefore) / massBefore;
    result.minValue = minValue(end);
    result.l1VsReference = std::numeric_limits<double>::quiet_NaN();
    if (setting.reference) {
        std::vector<double> reference = start;
        for (uint32_t i = 0; i < setting.steps; ++i) advanceReference(reference, surface, params, result.dt);
        result.l1VsReference = relativeL1(end, reference);
    }
    return result;
}

std::string bloodJson(const BloodSetting& setting, const BloodResult& result) {
    JsonLine line;
    line.add("grid", static_cast<long long>(setting.grid))
        .add("precision", storageName(setting.storage))
        .add("dt", result.dt)
        .add("steps", static_cast<long long>(setting.steps))
        .add("wet_fraction", setting.wetFraction)
        .add("threshold", setting.threshold)
        .add("ms_per_step", result.msPerStep)
        .add("mass_drift_rel", result.massDriftRel)
        .add("min_value", result.minValue)
        .add("l1_vs_reference", result.l1VsReference);
    return line.str();
}

std::string bloodTableHeader() {
    return "grid   precision  steps   wet    threshold  ms/step    mass drift   min value    L1 vs reference";
}

std::string bloodTableRow(const BloodSetting& setting, const BloodResult& result) {
    char text[200];
    std::snprintf(text, sizeof text, "%-6u %-10s %-7u %-6.2f %-10.3f %-10.4f %-12.3g %-12.3g %.3g", setting.grid,
                  storageName(setting.storage), setting.steps, setting.wetFraction, setting.threshold, result.msPerStep,
                  result.massDriftRel, result.minValue, result.l1VsReference);
    return text;
}

} // namespace sw::bench
