#pragma once
// The blood step on the CPU, in the three storages: the double-precision reference, and
// the GPU's fixed-point and fp32 schemes reproduced operation for operation (this file's
// float arithmetic is built without contraction, as the shaders' is `precise`).
// The GPU dispatches only active tiles; skipping a tile with no moving blood near it
// changes nothing, so these run the whole grid.
#include "blood_params.hpp"
#include "blood_surface.hpp"

#include <vector>

namespace sw::sims {

// One substep; `speedTimesDt` from planSubsteps (the GPU receives it as a float).
// `substep` is the substep's number, which the hashed rounding draws on: the mirror of a
// GPU field counts as GpuBlood::substepsRecorded() does, from 0 at the field's start.
void stepReference(std::vector<double>& amounts, const BloodSurface& surface, const BloodParams& params,
                   double speedTimesDt);
void stepFixed(std::vector<uint32_t>& amounts, const BloodSurface& surface, const BloodParams& params,
               float speedTimesDt, uint32_t substep);
void stepFp32(std::vector<float>& amounts, const BloodSurface& surface, const BloodParams& params,
              float speedTimesDt);

// Drying, once per frame: part of each texel's wet blood moves into its stain
// (shaders/sims/blood_dry.comp); `fraction32` from dryFraction32(). wet + stain is exact.
void dryFixed(std::vector<uint32_t>& wet, std::vector<uint32_t>& stains, uint32_t fraction32);
// The same in double precision, with fraction = 1 - exp(-rate dt) and the same dry-out rule.
void dryReference(std::vector<double>& wet, std::vector<double>& stains, double fraction);

// A whole frame: planSubsteps(dt) substeps of one of the above.
void advanceReference(std::vector<double>& amounts, const BloodSurface& surface, const BloodParams& params, double dt);
// advanceFixed numbers its substeps from `substep` and leaves it at the next one.
void advanceFixed(std::vector<uint32_t>& amounts, const BloodSurface& surface, const BloodParams& params, double dt,
                  uint32_t& substep);
void advanceFp32(std::vector<float>& amounts, const BloodSurface& surface, const BloodParams& params, double dt);

} // namespace sw::sims
