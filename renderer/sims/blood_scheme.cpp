#include "blood_scheme.hpp"

#include "fixed_point.hpp"
#include "seam_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>

namespace sw::sims {
namespace {

template <typename Real> struct Outflow {
    Real fractionX = 0, fractionY = 0; // of the texel's amount, each in [0, 0.5]
    int stepX = 0, stepY = 0;          // towards which neighbour: -1, 0, +1
};

// The shader's test: exponent bits all ones. Written on the bits for the same reason.
bool nonFinite(float value) {
    uint32_t bits = 0;
    std::memcpy(&bits, &value, sizeof bits);
    return (bits & 0x7f800000u) == 0x7f800000u;
}
bool nonFinite(double value) { return !std::isfinite(value); }

int signOf(double value) { return value > 0 ? 1 : (value < 0 ? -1 : 0); }

// Mirrors outflowOf() in shaders/sims/blood_common.glsl, in Real arithmetic.
template <typename Real> Outflow<Real> outflowOf(Real normalX, Real normalY, Real gravityX, Real gravityY, Real speedTimesDt) {
    Outflow<Real> result;
    const Real sx = normalX + gravityX;
    const Real sy = normalY + gravityY;
    if (nonFinite(sx) || nonFinite(sy)) return result;
    const Real dx = std::clamp(sx, Real(-1), Real(1));
    const Real dy = std::clamp(sy, Real(-1), Real(1));
    const Real cx = dx * dx * dx;
    const Real cy = dy * dy * dy;
    const Real fx = std::abs(cx) * speedTimesDt;
    const Real fy = std::abs(cy) * speedTimesDt;
    if (nonFinite(fx) || nonFinite(fy)) return result;
    result.fractionX = fx;
    result.fractionY = fy;
    result.stepX = signOf(dx);
    result.stepY = signOf(dy);
    return result;
}

// What one storage needs: is a texel moving, how much room has a target, and what does
// a texel send. Every storage caps a flux at a quarter of the target's room below the
// fixed scheme's texel capacity (sims_shared.h), so that all of them run one scheme.
struct ReferenceStorage {
    using Amount = double;
    using Real = double;
    double threshold;
    bool moving(double amount) const { return amount > 0 && amount >= threshold; }
    static double headroom(double target) {
        const double room = SW_BLOOD_TEXEL_CAPACITY / kFixedOne - target;
        return room > 0.0 ? room * 0.25 : 0.0;
    }
    void send(double amount, const Outflow<double>& outflow, uint32_t, double headroomX, double headroomY, double& sendX,
              double& sendY) const {
        sendX = outflow.stepX != 0 ? std::min(amount * outflow.fractionX, headroomX) : 0.0;
        sendY = outflow.stepY != 0 ? std::min(amount * outflow.fractionY, headroomY) : 0.0;
        sendY = std::min(sendY, amount - sendX);
    }
};

struct FixedStorage {
    using Amount = uint32_t;
    using Real = float;
    uint32_t threshold;
    BloodRounding rounding = BloodRounding::Hashed;
    uint32_t substep = 0; // the hashed rounding's input
    bool moving(uint32_t amount) const { return amount >= threshold; }
    static uint32_t headroom(uint32_t target) {
        return target < SW_BLOOD_TEXEL_CAPACITY ? (SW_BLOOD_TEXEL_CAPACITY - target) >> 2 : 0u;
    }
    static uint32_t fraction32(float fraction) { return static_cast<uint32_t>(std::min(fraction * 4294967296.0f, 4294967040.0f)); }
    // umulExtended + round half up, as the shaders do it.
    static uint32_t scaledRounded(uint32_t amount, uint32_t fraction) {
        const uint64_t product = uint64_t{amount} * fraction;
        return static_cast<uint32_t>(product >> 32) + static_cast<uint32_t>((product & 0xffffffffu) >> 31);
    }
    // The flux pass's rounding (blood_flux.comp's scaledRounded).
    uint32_t fluxRounded(uint32_t amount, uint32_t fraction, uint32_t texel, uint32_t axis) const {
        if (rounding == BloodRounding::Nearest) return scaledRounded(amount, fraction);
        const uint64_t product = uint64_t{amount} * fraction;
        const auto dropped = static_cast<uint32_t>(product & 0xffffffffu);
        return static_cast<uint32_t>(product >> 32) + (dropped > gpu::swBloodRoundingBits(texel, axis, substep) ? 1u : 0u);
    }
    void send(uint32_t amount, const Outflow<float>& outflow, uint32_t texel, uint32_t headroomX, uint32_t headroomY,
              int32_t& sendX, int32_t& sendY) const {
        const uint32_t x = outflow.stepX != 0 ? std::min(fluxRounded(amount, fraction32(outflow.fractionX), texel, 0), headroomX) : 0u;
        uint32_t y = outflow.stepY != 0 ? std::min(fluxRounded(amount, fraction32(outflow.fractionY), texel, 1), headroomY) : 0u;
        y = std::min(y, amount - x);
        sendX = static_cast<int32_t>(x);
        sendY = static_cast<int32_t>(y);
    }
};

struct Fp32Storage {
    using Amount = float;
    using Real = float;
    float threshold;
    bool moving(float amount) const { return amount > 0.0f && amount >= threshold; }
    static float headroom(float target) {
        const float room = static_cast<float>(SW_BLOOD_TEXEL_CAPACITY / kFixedOne) - target;
        return room > 0.0f ? room * 0.25f : 0.0f;
    }
    void send(float amount, const Outflow<float>& outflow, uint32_t, float headroomX, float headroomY, float& sendX,
              float& sendY) const {
        sendX = outflow.stepX != 0 ? std::min(amount * outflow.fractionX, headroomX) : 0.0f;
        sendY = outflow.stepY != 0 ? std::min(amount * outflow.fractionY, headroomY) : 0.0f;
        sendY = std::min(sendY, amount - sendX);
    }
};

template <typename Amount> struct FluxOf { using type = Amount; };
template <> struct FluxOf<uint32_t> { using type = int32_t; };

template <typename Amount> Amount magnitude(typename FluxOf<Amount>::type flux) {
    return static_cast<Amount>(flux < 0 ? -flux : flux);
}

// Flux pass then gather pass, as blood_flux.comp and blood_gather.comp do them. A texel
// sends across the side its outflow points to, to whatever is there (its grid neighbour,
// or across a seam), and takes in across each side, in BloodSide order, what was sent
// towards it.
// `seams` is buildSeamTable(surface), built once per run of steps.
template <typename Storage>
void step(std::vector<typename Storage::Amount>& amounts, const BloodSurface& surface, const BloodSeamTable& seams,
          const BloodParams& params, typename Storage::Real speedTimesDt, const Storage& storage) {
    using Amount = typename Storage::Amount;
    using Real = typename Storage::Real;
    using Flux = typename FluxOf<Amount>::type;
    const auto texels = static_cast<uint32_t>(amounts.size());
    std::vector<Flux> fluxX(amounts.size(), Flux(0)), fluxY(amounts.size(), Flux(0));
    for (uint32_t i = 0; i < texels; ++i) {
        const Amount amount = amounts[i];
        if (!storage.moving(amount)) continue;
        Outflow<Real> outflow = outflowOf<Real>(surface.normals[2 * i], surface.normals[2 * i + 1],
                                                static_cast<Real>(params.gravityX), static_cast<Real>(params.gravityY),
                                                speedTimesDt);
        // Nothing is sent across a wall (the grid's edge, or a side a seam closed).
        uint32_t targetX = i, targetY = i;
        BloodSide back{};
        if (outflow.stepX != 0 &&
            !neighbourAcross(surface, seams, i, outflow.stepX > 0 ? BloodSide::PosX : BloodSide::NegX, targetX, back))
            outflow.stepX = 0;
        if (outflow.stepY != 0 &&
            !neighbourAcross(surface, seams, i, outflow.stepY > 0 ? BloodSide::PosY : BloodSide::NegY, targetY, back))
            outflow.stepY = 0;
        // A side the outflow does not cross has no target (neighbourAcross may have left it anywhere).
        const Amount headroomX = outflow.stepX != 0 ? Storage::headroom(amounts[targetX]) : Amount(0);
        const Amount headroomY = outflow.stepY != 0 ? Storage::headroom(amounts[targetY]) : Amount(0);
        Flux sendX{}, sendY{};
        storage.send(amount, outflow, i, headroomX, headroomY, sendX, sendY);
        fluxX[i] = static_cast<Flux>(outflow.stepX) * sendX;
        fluxY[i] = static_cast<Flux>(outflow.stepY) * sendY;
    }
    for (uint32_t i = 0; i < texels; ++i) {
        Amount inflow = Amount(0);
        for (const BloodSide side : {BloodSide::NegX, BloodSide::PosX, BloodSide::NegY, BloodSide::PosY}) {
            uint32_t from = 0;
            BloodSide back{};
            if (!neighbourAcross(surface, seams, i, side, from, back)) continue;
            // What `from` sent across its side `back`, the one facing this texel.
            const Flux sent = back == BloodSide::PosX ? fluxX[from]
                              : back == BloodSide::NegX ? -fluxX[from]
                              : back == BloodSide::PosY ? fluxY[from]
                                                        : -fluxY[from];
            if (sent > 0) inflow += static_cast<Amount>(sent);
        }
        const Amount kept = amounts[i] - magnitude<Amount>(fluxX[i]) - magnitude<Amount>(fluxY[i]);
        amounts[i] = kept + inflow;
    }
}

template <typename StepOne> void advance(const BloodParams& params, double dt, StepOne stepOne) {
    validate(params);
    const SubstepPlan plan = planSubsteps(dt, params.speed);
    for (uint32_t i = 0; i < plan.count; ++i) stepOne(plan.speedTimesDt);
}

} // namespace

void stepReference(std::vector<double>& amounts, const BloodSurface& surface, const BloodParams& params,
                   double speedTimesDt) {
    step(amounts, surface, buildSeamTable(surface), params, speedTimesDt, ReferenceStorage{params.threshold});
}

void stepFixed(std::vector<uint32_t>& amounts, const BloodSurface& surface, const BloodParams& params,
               float speedTimesDt, uint32_t substep) {
    step(amounts, surface, buildSeamTable(surface), params, speedTimesDt,
         FixedStorage{thresholdSteps(params.threshold), params.rounding, substep});
}

void stepFp32(std::vector<float>& amounts, const BloodSurface& surface, const BloodParams& params, float speedTimesDt) {
    step(amounts, surface, buildSeamTable(surface), params, speedTimesDt, Fp32Storage{static_cast<float>(params.threshold)});
}

void dryFixed(std::vector<uint32_t>& wet, std::vector<uint32_t>& stains, uint32_t fraction32) {
    for (size_t i = 0; i < wet.size(); ++i) {
        const uint32_t amount = wet[i];
        const uint32_t dried =
            std::min(amount < SW_BLOOD_DRY_ALL_BELOW ? amount : FixedStorage::scaledRounded(amount, fraction32), SW_BLOOD_STAIN_LIMIT);
        if (stains[i] >= SW_BLOOD_STAIN_LIMIT || dried == 0) continue;
        wet[i] -= dried;
        stains[i] += dried;
    }
}

void dryReference(std::vector<double>& wet, std::vector<double>& stains, double fraction) {
    const double allBelow = SW_BLOOD_DRY_ALL_BELOW / kFixedOne;
    const double limit = SW_BLOOD_STAIN_LIMIT / kFixedOne;
    for (size_t i = 0; i < wet.size(); ++i) {
        const double dried = wet[i] < allBelow ? wet[i] : wet[i] * fraction;
        if (stains[i] >= limit || dried <= 0.0) continue;
        wet[i] -= dried;
        stains[i] += dried;
    }
}

void advanceReference(std::vector<double>& amounts, const BloodSurface& surface, const BloodParams& params, double dt) {
    const BloodSeamTable seams = buildSeamTable(surface);
    const ReferenceStorage storage{params.threshold};
    advance(params, dt, [&](double s) { step(amounts, surface, seams, params, s, storage); });
}

void advanceFixed(std::vector<uint32_t>& amounts, const BloodSurface& surface, const BloodParams& params, double dt,
                  uint32_t& substep) {
    const BloodSeamTable seams = buildSeamTable(surface);
    FixedStorage storage{thresholdSteps(params.threshold), params.rounding, substep};
    advance(params, dt, [&](double s) {
        step(amounts, surface, seams, params, static_cast<float>(s), storage);
        ++storage.substep;
    });
    substep = storage.substep;
}

void advanceFp32(std::vector<float>& amounts, const BloodSurface& surface, const BloodParams& params, double dt) {
    const BloodSeamTable seams = buildSeamTable(surface);
    const Fp32Storage storage{static_cast<float>(params.threshold)};
    advance(params, dt, [&](double s) { step(amounts, surface, seams, params, static_cast<float>(s), storage); });
}

} // namespace sw::sims
