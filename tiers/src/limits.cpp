#include "sw/tiers/limits.hpp"

#include <array>

namespace sw::tiers {
namespace {

constexpr uint32_t U = kUnlimited;

// The limits of docs/tiers.md. Sources: the course article's table (ps1.1: 8 + 4 texture
// reads, no sqrt/sine; ps2.0: 64 + 32, dependent reads; ps3.0: unlimited, flow control;
// vs1.1: 128; vs2.0: 256; vs3.0: unlimited, flow control, vertex texture reads) and
// Microsoft's D3D9 assembly reference ("Pixel Shader Differences", "Vertex Shader
// Differences", "ps_3_0 Registers", "vs_3_0 Registers") for the finer rules. Where the
// article says "unlimited" for ps3.0/vs3.0, the reference's guaranteed 512 slots apply.
// Interpolated inputs: the texcoord and colour registers together (4 + 2, 8 + 2, 10),
// since GLSL cannot say which interpolant is a colour.
constexpr std::array<StageLimits, 9> kLimits{{
    // tier, stage, arith, tex, total, temps, consts, inputs, samplers, tex reads, dep levels,
    // coords=interpolants, flow, nesting, derivs, implicit LOD in varying flow, explicit LOD only,
    // rcp/rsq functions, integers, storage buffers, reference
    {Tier::PS11, Stage::Fragment, 8, 4, U, 2, 8, 6, 4, U, 1, true, 0, 0, 0, false, false, false,
     IntegerUse::None, 0, "article table; D3D9 reference: ps_1_1 registers, Pixel Shader Differences"},
    {Tier::PS20, Stage::Fragment, 64, 32, U, 12, 32, 10, 16, U, 4, false, 0, 0, 0, false, false, true,
     IntegerUse::None, 0, "article table; D3D9 reference: ps_2_0 registers, dependent-read depth 4"},
    {Tier::PS30, Stage::Fragment, U, U, 512, 32, 224, 10, 16, U, U, false, U, 24, U, false, false, true,
     IntegerUse::LoopCountersOnly, 0,
     "D3D9 reference: ps_3_0 (512 slots guaranteed, 224 float constants, nesting 24)"},
    {Tier::PS11, Stage::Vertex, U, U, 128, 12, 96, 16, 0, 0, U, false, 0, 0, 0, false, true, true,
     IntegerUse::None, 0, "article table; D3D9 reference: vs_1_1 registers"},
    {Tier::PS20, Stage::Vertex, U, U, 256, 12, 256, 16, 0, 0, U, false, 0, 0, 0, false, true, true,
     IntegerUse::None, 0, "article table; D3D9 reference: vs_2_0 registers (static branches treated as flow control)"},
    {Tier::PS30, Stage::Vertex, U, U, 512, 32, 256, 16, 4, U, U, false, U, 24, 0, false, true, true,
     IntegerUse::LoopCountersOnly, 0, "D3D9 reference: vs_3_0 (512 slots guaranteed, texldl only, 4 samplers)"},
    // Compute has no Direct3D 9 model: parsed and counted, never held to a budget.
    {Tier::PS11, Stage::Compute, U, U, U, U, U, U, U, U, U, false, U, U, U, true, false, true,
     IntegerUse::Any, U, "no D3D9 model: informational counts only"},
    {Tier::PS20, Stage::Compute, U, U, U, U, U, U, U, U, U, false, U, U, U, true, false, true,
     IntegerUse::Any, U, "no D3D9 model: informational counts only"},
    {Tier::PS30, Stage::Compute, U, U, U, U, U, U, U, U, U, false, U, U, U, true, false, true,
     IntegerUse::Any, U, "no D3D9 model: informational counts only"},
}};

} // namespace

const StageLimits& limitsFor(Tier tier, Stage stage) {
    for (const StageLimits& row : kLimits)
        if (row.tier == tier && row.stage == stage) return row;
    return kLimits.front();
}

} // namespace sw::tiers
