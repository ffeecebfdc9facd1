#include "blood_bench.hpp"

#include "json_line.hpp"

#include "blood_gpu.hpp"
#include "blood_scenes.hpp"
#include "blood_scheme.hpp"
#include "field_stats.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace sw::bench {

using namespace sims;

std::vector<BloodSetting> bloodSettings(bool quick) {
    std::vector<BloodSetting> settings;
    const BloodStorage storages[] = {BloodStorage::Fixed32, BloodStorage::Fp32, BloodStorage::Fp16};
    if (quick) {
        for (BloodStorage storage : storages)
            for (double wet : {0.1, 1.0})
                settings.push_back({.grid = 64, .storage = storage, .steps = 200, .wetFraction = wet,
                                    .cpuModel = storage == BloodStorage::Fixed32});
        settings.push_back({.grid = 64, .steps = 200, .wetFraction = 0.25, .rounding = BloodRounding::Nearest,
                            .checkpoints = {100, 200}, .cpuModel = true});
        return settings;
    }
    // Accuracy on the spec's 128^2 field with the stop threshold off: one run to 100k
    // steps per storage and rounding, a row at each checkpoint (the error against steps),
    // the fixed-point CPU mirror run alongside.
    const std::vector<uint32_t> checkpoints = {1000, 3000, 10000, 30000, 100000};
    for (BloodRounding rounding : {BloodRounding::Hashed, BloodRounding::Nearest})
        settings.push_back({.grid = 128, .steps = 100000, .wetFraction = 0.25, .rounding = rounding,
                            .checkpoints = checkpoints, .cpuModel = true});
    settings.push_back({.grid = 128, .storage = BloodStorage::Fp32, .steps = 100000, .wetFraction = 0.25,
                        .checkpoints = checkpoints});
    // fp16 is off by 1e-3 within 1000 steps already: 10k show its trend.
    settings.push_back({.grid = 128, .storage = BloodStorage::Fp16, .steps = 10000, .wetFraction = 0.25,
                        .checkpoints = {1000, 3000, 10000}});
    // The stop threshold on, where it amplifies tiny differences.
    for (BloodRounding rounding : {BloodRounding::Hashed, BloodRounding::Nearest})
        settings.push_back({.grid = 128, .steps = 1000, .wetFraction = 0.25, .threshold = 0.05, .rounding = rounding});
    for (BloodStorage storage : {BloodStorage::Fp32, BloodStorage::Fp16})
        settings.push_back({.grid = 128, .storage = storage, .steps = 1000, .wetFraction = 0.25, .threshold = 0.05});
    // Cost against grid size and wet area.
    for (uint32_t grid : {256u, 512u, 1024u, 2048u})
        for (double wet : {0.01, 0.1, 1.0})
            for (BloodStorage storage : storages)
                settings.push_back({.grid = grid, .storage = storage, .steps = grid >= 2048 ? 10u : 20u, .wetFraction = wet});
    return settings;
}

const std::vector<double>& BloodReferences::at(const BloodSurface& surface, const std::vector<double>& start,
                                               const BloodParams& params, double dt, uint32_t steps) {
    Run* run = nullptr;
    for (Run& candidate : runs_)
        if (candidate.width == surface.width && candidate.height == surface.height &&
            candidate.threshold == params.threshold && candidate.dt == dt && candidate.start == start)
            run = &candidate;
    if (run == nullptr) {
        runs_.push_back({surface.width, surface.height, params.threshold, dt, start, start, 0, {}});
        run = &runs_.back();
    }
    if (const auto kept = run->kept.find(steps); kept != run->kept.end()) return kept->second;
    if (steps < run->steps) throw std::logic_error("BloodReferences: step counts must be asked for in ascending order");
    for (; run->steps < steps; ++run->steps) advanceReference(run->amounts, surface, params, dt);
    return run->kept[steps] = run->amounts;
}

namespace {

double largestError(const std::vector<double>& amounts, const std::vector<double>& reference) {
    double largest = 0.0;
    for (size_t i = 0; i < amounts.size(); ++i) largest = std::max(largest, std::abs(amounts[i] - reference[i]));
    return largest;
}

} // namespace

std::vector<BloodResult> runBloodSetting(vk::Context& context, const BloodSetting& setting, BloodReferences& references) {
    const BloodSurface surface = scenes::noisySurface(setting.grid, setting.grid, 1.0f);
    BloodParams params;
    params.threshold = setting.threshold;
    params.rounding = setting.rounding;
    const double dt = cflStep(params.speed);
    const bool fixed = setting.storage == BloodStorage::Fixed32;

    GpuBlood blood(context, surface, setting.storage);
    blood.setAmounts(scenes::blob(surface, setting.wetFraction, 1.0));
    const std::vector<double> start = blood.amountsInUnits(); // after quantisation: both start equal
    const double massBefore = fixed ? totalMass(blood.fixedAmounts()) : totalMass(start);
    std::vector<uint32_t> mirror = fixed && setting.cpuModel ? blood.fixedAmounts() : std::vector<uint32_t>{};
    uint32_t mirrorSubstep = blood.substepsRecorded();

    const std::vector<uint32_t> rows = setting.checkpoints.empty() ? std::vector<uint32_t>{setting.steps} : setting.checkpoints;
    std::vector<BloodResult> results;
    uint32_t done = 0;
    for (const uint32_t steps : rows) {
        BloodResult result;
        result.steps = steps;
        result.dt = dt;
        const BloodRun run = blood.advance(dt, params, steps - done);
        result.msPerStep = run.gpuMilliseconds / std::max(1u, run.substeps);
        const std::vector<double> end = blood.amountsInUnits();
        const double massAfter = fixed ? totalMass(blood.fixedAmounts()) : totalMass(end);
        result.massDriftRel = (massAfter - massBefore) / massBefore;
        result.minValue = minValue(end);
        result.l1VsReference = result.maxAbsError = std::numeric_limits<double>::quiet_NaN();
        if (setting.reference) {
            const std::vector<double>& reference = references.at(surface, start, params, dt, steps);
            result.l1VsReference = relativeL1(end, reference);
            result.maxAbsError = largestError(end, reference);
        }
        if (!mirror.empty()) {
            for (uint32_t i = done; i < steps; ++i) advanceFixed(mirror, surface, params, dt, mirrorSubstep);
            result.equalsCpuModel = mirror == blood.fixedAmounts();
        }
        done = steps;
        results.push_back(result);
    }
    return results;
}

std::string bloodJson(const BloodSetting& setting, const BloodResult& result) {
    JsonLine line;
    line.add("grid", static_cast<long long>(setting.grid)).add("precision", storageName(setting.storage));
    if (setting.storage == BloodStorage::Fixed32) line.add("rounding", roundingName(setting.rounding));
    else line.addNull("rounding"); // a float storage rounds as its arithmetic does
    line.add("dt", result.dt)
        .add("steps", static_cast<long long>(result.steps))
        .add("wet_fraction", setting.wetFraction)
        .add("threshold", setting.threshold)
        .add("ms_per_step", result.msPerStep)
        .add("mass_drift_rel", result.massDriftRel)
        .add("min_value", result.minValue)
        .add("l1_vs_reference", result.l1VsReference)
        .add("max_abs_error", result.maxAbsError);
    if (result.equalsCpuModel) line.addBool("equals_cpu_model", *result.equalsCpuModel);
    else line.addNull("equals_cpu_model");
    return line.str();
}

std::string bloodTableHeader() {
    return "grid   precision rounding steps   wet    threshold  ms/step    mass drift   min value    L1 vs ref    max error    = CPU";
}

std::string bloodTableRow(const BloodSetting& setting, const BloodResult& result) {
    const bool fixed = setting.storage == BloodStorage::Fixed32;
    char text[240];
    std::snprintf(text, sizeof text, "%-6u %-9s %-8s %-7u %-6.2f %-10.3f %-10.4f %-12.3g %-12.3g %-12.3g %-12.3g %s",
                  setting.grid, storageName(setting.storage), fixed ? roundingName(setting.rounding) : "-", result.steps,
                  setting.wetFraction, setting.threshold, result.msPerStep, result.massDriftRel, result.minValue,
                  result.l1VsReference, result.maxAbsError,
                  result.equalsCpuModel ? (*result.equalsCpuModel ? "yes" : "NO") : "-");
    return text;
}

} // namespace sw::bench
