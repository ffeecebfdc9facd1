#include "temporaries.hpp"

#include "spirv_operands.hpp"

#include <spirv/unified1/spirv.hpp>

#include <algorithm>

namespace sw::tiers {
namespace {

constexpr int kMaxRounds = 16; // alias and loop extension settle in two or three

} // namespace

TemporaryEstimate estimateTemporaries(const SpirvModule& module, std::span<const Instruction> body,
                             const std::vector<std::vector<uint32_t>>& operands,
                             const std::vector<RegisterRole>& roles, const ControlFlow& flow) {
    std::vector<size_t> lastUse(module.bound(), 0);
    std::vector<size_t> aliasAt; // body indices of alias instructions
    for (size_t i = 0; i < body.size(); ++i)
        if (roles[i] == RegisterRole::Alias && body[i].resultId != 0) aliasAt.push_back(i);
    auto use = [&](uint32_t id, size_t at) {
        if (at > lastUse[id]) {
            lastUse[id] = at;
            return true;
        }
        return false;
    };
    for (size_t i = 0; i < body.size(); ++i) {
        if (body[i].opcode == spv::OpPhi) {
            // A phi's value is read at the end of the block it comes from.
            for (const PhiIncoming& incoming : phiIncoming(module, body[i])) {
                const auto end = flow.blockTerminator.find(incoming.parentBlock);
                use(incoming.value, end != flow.blockTerminator.end() ? end->second : i);
            }
        } else {
            for (uint32_t id : operands[i]) use(id, i);
        }
    }
    // Aliases keep their operands alive; a value used inside a loop but defined before
    // it stays live to the loop's end, since the next iteration reads it again.
    for (int round = 0; round < kMaxRounds; ++round) {
        bool changed = false;
        for (auto it = aliasAt.rbegin(); it != aliasAt.rend(); ++it)
            for (uint32_t id : operands[*it]) changed = use(id, lastUse[body[*it].resultId]) || changed;
        for (const FlowConstruct& loop : flow.constructs) {
            if (loop.kind != ConstructKind::Loop || loop.end <= loop.begin) continue;
            for (size_t i = 0; i < body.size(); ++i) {
                const uint32_t id = body[i].resultId;
                if (id != 0 && i < loop.begin && lastUse[id] >= loop.begin && lastUse[id] < loop.end)
                    changed = use(id, loop.end - 1) || changed;
            }
        }
        if (!changed) break;
    }
    // Live registers at each position: [definition, last use). A result may take the
    // register of an operand read for the last time by the same instruction.
    std::vector<int> delta(body.size() + 1, 0);
    for (size_t i = 0; i < body.size(); ++i) {
        const uint32_t id = body[i].resultId;
        if (roles[i] != RegisterRole::Register || id == 0 || lastUse[id] <= i) continue;
        delta[i] += 1;
        delta[lastUse[id]] -= 1;
    }
    TemporaryEstimate estimate;
    int live = 0;
    for (size_t i = 0; i < delta.size(); ++i) {
        live += delta[i];
        if (live > static_cast<int>(estimate.registers)) {
            estimate.registers = static_cast<uint32_t>(live);
            estimate.at = i;
        }
    }
    return estimate;
}

} // namespace sw::tiers
