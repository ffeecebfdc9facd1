#pragma once
// What each (tier, stage) may use. The numbers live in one table, in limits.cpp,
// next to their references; nothing else in the code hard-codes a limit.
#include "sw/tiers/tier.hpp"

#include <cstdint>
#include <limits>

namespace sw::tiers {

inline constexpr uint32_t kUnlimited = std::numeric_limits<uint32_t>::max();

enum class IntegerUse {
    None,             // no integer registers at all (ps1.1, ps2.0, vs1.1, vs2.0)
    LoopCountersOnly, // the aL loop counter: add, subtract and compare only (ps3.0, vs3.0)
    Any,              // compute: no Direct3D 9 model to hold it to
};

struct StageLimits {
    Tier tier;
    Stage stage;
    // Slot budgets. ps1.1/ps2.0 count arithmetic and texture slots separately;
    // ps3.0 and the vertex models have one budget for everything (totalSlots).
    uint32_t arithmeticSlots;
    uint32_t textureSlots;
    uint32_t totalSlots;
    uint32_t temporaries;    // vec4 r# registers
    uint32_t uniformVectors; // vec4 c# registers
    uint32_t inputs;         // fragment: interpolated vec4 inputs; vertex: v# input registers
    uint32_t samplers;
    uint32_t textureReads;          // sample instructions at all: vs1.1/vs2.0 have none
    uint32_t dependentReadLevels;   // levels of texture indirection
    bool coordinatesMustBeInterpolants; // ps1.1: a coordinate is an unmodified texcoord
    uint32_t flowControlConstructs; // if/loop/switch left after optimisation
    uint32_t flowControlNesting;
    uint32_t derivatives;           // dFdx, dFdy, fwidth
    bool implicitLodInVaryingFlow;  // implicit-LOD sampling inside non-uniform flow control
    bool explicitLodOnly;           // vs3.0 texture reads: texldl only
    bool rcpRsqFunctions;           // division by a variable, normalize, pow, sin, ...
    IntegerUse integers;
    uint32_t storageBuffers;        // Direct3D 9 has none
    const char* reference;          // where the row's numbers come from
};

const StageLimits& limitsFor(Tier tier, Stage stage);

} // namespace sw::tiers
