#pragma once
// The structured control flow left in a function after optimisation: each if, loop,
// switch and conditional break, how deeply they nest, and which instructions they
// enclose. `if (c) discard;` is recognised as texkill and is no construct.
#include "sw/tiers/spirv_module.hpp"

#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

namespace sw::tiers {

enum class ConstructKind { Selection, Loop, Switch, ConditionalBreak };

struct FlowConstruct {
    ConstructKind kind = ConstructKind::Selection;
    size_t at = 0;               // body index of its merge instruction (or of the branch)
    uint32_t mergeLabel = 0;     // 0 for a conditional break
    std::vector<uint32_t> conditions; // the values that decide it: the if's condition,
                                      // a loop's test and its conditional breaks
    bool hasElse = false;
    uint32_t caseCount = 0;      // switch targets besides the default
    uint32_t nesting = 0;        // 1 for an outermost construct
    int parent = -1;             // enclosing construct, -1 at top level
    size_t begin = 0;            // body index where it opens
    size_t end = 0;              // body index of its merge block's label (body size when absent)
};

struct ControlFlow {
    std::vector<FlowConstruct> constructs;
    std::vector<int> innermost;  // per body instruction: innermost open construct, -1 when none
    uint32_t maxNesting = 0;
    uint32_t discardIdioms = 0;  // `if (c) discard;` seen as texkill
    std::unordered_map<uint32_t, size_t> blockLabel;      // label -> body index of its OpLabel
    std::unordered_map<uint32_t, size_t> blockTerminator; // label -> body index of its terminator
    std::unordered_map<uint32_t, int> constructByMerge;   // merge label -> construct
};

ControlFlow analyzeControlFlow(const SpirvModule& module, std::span<const Instruction> body);

} // namespace sw::tiers
