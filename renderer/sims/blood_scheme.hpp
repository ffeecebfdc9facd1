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
void stepReference(std::vector<double>& amounts, const BloodSurface& surface, const BloodParams& params,
                   double speedTimesDt);
void stepFixed(std::vector<uint32_t>& amounts, const BloodSurface& surface, const BloodParams& params,
               float speedTimesDt);
void stepFp32(std::vector<float>& amounts, const BloodSurface& surface, const BloodParams& params,
              float speedTimesDt);

// A whole frame: planSubsteps(dt) substeps of one of the above.
void advanceReference(std::vector<double>& amounts, const BloodSurface& surface, const BloodParams& params, double dt);
void advanceFixed(std::vector<uint32_t>& amounts, const BloodSurface& surface, const BloodParams& params, double dt);
void advanceFp32(std::vector<float>& amounts, const BloodSurface& surface, const BloodParams& params, double dt);

} // namespace sw::sims
