#pragma once
// Holds a SPIR-V module (as the renderer loads it, after spirv-opt) to a tier's budget.
#include "sw/tiers/report.hpp"
#include "sw/tiers/spirv_module.hpp" // InvalidSpirv
#include "sw/tiers/tier.hpp"

#include <cstdint>
#include <span>

namespace sw::tiers {

// Analyses the entry point of `stage` in `spirv`. Throws InvalidSpirv, with a message,
// for words that are no valid module or have no such entry point; over-budget shaders
// are not an error but a Report whose verdict is Exceeds.
Report analyze(std::span<const uint32_t> spirv, Stage stage, Tier tier);

} // namespace sw::tiers
