#pragma once
// What a blood simulation is asked to do, and how a frame's time step becomes CFL-safe substeps.
#include <cstdint>

namespace sw::sims {

// How the GPU stores amounts. Fixed32 conserves mass exactly; Fp32 is the float
// comparison the benchmark measures drift against; Fp16 halves the field's memory and
// bandwidth (arithmetic stays fp32) and shows what that costs in accuracy.
enum class BloodStorage { Fixed32, Fp32, Fp16 };
const char* storageName(BloodStorage storage); // "fixed32", "fp32", "fp16"

// How a fixed-point flux is rounded to a whole step (SW_BLOOD_ROUNDING_* in sims_shared.h).
// Hashed is the scheme's; nearest stays for the benchmark, which shows its errors adding
// up over a long run.
enum class BloodRounding { Nearest, Hashed };
const char* roundingName(BloodRounding rounding); // "nearest", "hashed"

struct BloodParams {
    double speed = 60.0;    // texels per second at |direction| = 1 along an axis
    double threshold = 0.0; // units: a texel holding less stays put (the trail)
    float gravityX = 0.0f;  // tangent-space gravity, added to the normal map's x,y
    float gravityY = -1.0f;
    double dryRate = 0.0;   // 1/s: wet blood dries into the stain as exp(-rate t); 0: never
    BloodRounding rounding = BloodRounding::Hashed; // fixed storage only
};

// The part of a texel's wet blood that dries in a frame of `dt` seconds, 1 - exp(-rate dt),
// in 0.32 fixed point (what the drying pass receives); 0 when drying is off or dt is not
// positive and finite.
uint32_t dryFraction32(double dryRate, double dt);

// A substep moves at most half a texel per axis (|dx|, |dy| <= 1 after the clamp), so a
// texel sends at most its whole amount: speed * substep <= 0.5 is the CFL bound.
inline constexpr double kMaxCourantPerAxis = 0.5;
// A frame longer than this many CFL steps (a hitch, a debugger stop) runs only this
// many: the simulation slows down rather than stalling the frame.
inline constexpr uint32_t kMaxSubsteps = 4096;

struct SubstepPlan {
    uint32_t count = 0;        // 0: nothing to do (dt not positive or not finite)
    double substep = 0.0;      // seconds
    double speedTimesDt = 0.0; // the CFL number per axis, <= 0.5
};

// n = ceil(dt / dt_cfl) substeps of dt / n: any frame time gives the same physics.
SubstepPlan planSubsteps(double dt, double speed);

// The largest stable substep for `speed`.
double cflStep(double speed);

// Throws std::invalid_argument for a speed, threshold or drying rate that is negative or
// not finite.
void validate(const BloodParams& params);

} // namespace sw::sims
