#pragma once
// What the analyzer found for one (shader, tier) variant, and what broke the budget.
#include "sw/tiers/limits.hpp"
#include "sw/tiers/tier.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace sw::tiers {

struct SlotCounts {
    uint32_t arithmetic = 0; // ALU, integer and derivative slots
    uint32_t texture = 0;    // samples and texkill
    uint32_t flowControl = 0;// if/else/endif, loop/endloop, break (ps3.0/vs3.0 costs)
    uint32_t total() const { return arithmetic + texture + flowControl; }
};

struct Violation {
    std::string rule;      // what is limited: "arithmetic slots", "function normalize"
    uint32_t used = 0;
    uint32_t allowed = 0;
    std::string message;   // for people: "77 arithmetic slots, at most 64"
    std::optional<uint32_t> line; // source line, when the module carries OpLine
    std::string file;      // source file named by the OpLine, when known
};

enum class Verdict { Fits, Exceeds };

struct Report {
    Tier tier = Tier::PS20;
    Stage stage = Stage::Fragment;
    std::string model;         // "ps2.0", "vs2.0", "cs"
    StageLimits limits{};      // the budget it was held to

    SlotCounts slots;
    uint32_t fusedMultiplyAdds = 0; // multiplies folded into the add that uses them (mad)
    uint32_t textureReads = 0;      // sample instructions
    uint32_t dependentDepth = 0;    // levels of texture indirection (a plain read is 1)
    bool dependentDepthUnbounded = false;
    bool flowControl = false;       // any if/loop/switch left after optimisation
    uint32_t flowControlNesting = 0;
    uint32_t derivatives = 0;
    uint32_t integerOps = 0;
    std::vector<std::string> sm2Functions; // functions needing rcp/rsq/exp/log/sincos, in order of use
    uint32_t interpolants = 0;      // fragment: interpolated vec4 inputs; vertex: input registers
    uint32_t uniformVectors = 0;
    uint32_t samplers = 0;
    uint32_t temporaries = 0;       // estimate (docs/tiers.md)
    std::vector<std::string> notes; // what was assumed, e.g. compute instructions without a cost

    std::vector<Violation> violations;
    Verdict verdict() const { return violations.empty() ? Verdict::Fits : Verdict::Exceeds; }
};

const char* verdictName(Verdict verdict); // "fits", "exceeds"

} // namespace sw::tiers
