#pragma once
// `swbench blood`: the blood field's cost and error for a list of settings.
#include "blood_params.hpp"

#include <cstdint>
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
};

struct BloodResult {
    double dt = 0.0;
    double msPerStep = 0.0;
    double massDriftRel = 0.0;
    double minValue = 0.0;
    double l1VsReference = 0.0; // NaN when the reference was not run
};

// quick: a handful of small settings for CI; otherwise the table in docs/sims.md.
std::vector<BloodSetting> bloodSettings(bool quick);
BloodResult runBloodSetting(vk::Context& context, const BloodSetting& setting);
std::string bloodJson(const BloodSetting& setting, const BloodResult& result);
std::string bloodTableHeader();
std::string bloodTableRow(const BloodSetting& setting, const BloodResult& result);

} // namespace sw::bench
