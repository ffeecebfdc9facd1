#include "control_flow.hpp"

#include "spirv_operands.hpp"

#include <spirv/unified1/spirv.hpp>

#include <algorithm>
#include <string>
#include <unordered_set>

namespace sw::tiers {
namespace {

bool isDiscard(uint32_t opcode) { return opcode == spv::OpKill || opcode == spv::OpTerminateInvocation; }

// Labels of blocks that do nothing but discard (line info aside).
std::unordered_set<uint32_t> discardOnlyBlocks(std::span<const Instruction> body) {
    std::unordered_set<uint32_t> blocks;
    uint32_t label = 0;
    bool onlyDiscard = false;
    for (const Instruction& in : body) {
        if (in.opcode == spv::OpLabel) {
            label = in.resultId;
            onlyDiscard = true;
        } else if (in.opcode == spv::OpLine || in.opcode == spv::OpNoLine) {
            continue;
        } else if (isDiscard(in.opcode)) {
            if (onlyDiscard && label != 0) blocks.insert(label);
            onlyDiscard = false;
        } else {
            onlyDiscard = false;
        }
    }
    return blocks;
}

// The merge instruction of the block being read, until its terminator.
struct PendingMerge {
    bool active = false;
    uint32_t opcode = 0;
    uint32_t mergeLabel = 0;
    size_t at = 0;
    void reset() { *this = PendingMerge{}; }
    explicit operator bool() const { return active; }
    const PendingMerge* operator->() const { return this; }
};

} // namespace

ControlFlow analyzeControlFlow(const SpirvModule& module, std::span<const Instruction> body) {
    ControlFlow flow;
    flow.innermost.assign(body.size(), -1);
    const std::unordered_set<uint32_t> discardBlocks = discardOnlyBlocks(body);
    std::vector<int> open;
    PendingMerge pending;
    uint32_t currentBlock = 0;

    auto label = [&](uint32_t id) {
        const Instruction& def = module.require(id, "branch target");
        if (def.opcode != spv::OpLabel) throw InvalidSpirv("branch target %" + std::to_string(id) + " is no label");
        return id;
    };
    auto innermostLoop = [&]() -> FlowConstruct* {
        for (auto it = open.rbegin(); it != open.rend(); ++it)
            if (flow.constructs[static_cast<size_t>(*it)].kind == ConstructKind::Loop)
                return &flow.constructs[static_cast<size_t>(*it)];
        return nullptr;
    };
    auto add = [&](FlowConstruct construct, bool opens) {
        construct.parent = open.empty() ? -1 : open.back();
        construct.nesting = static_cast<uint32_t>(open.size()) + 1;
        construct.end = body.size();
        flow.maxNesting = std::max(flow.maxNesting, construct.nesting);
        flow.constructs.push_back(std::move(construct));
        const int index = static_cast<int>(flow.constructs.size() - 1);
        if (opens) {
            open.push_back(index);
            flow.constructByMerge[flow.constructs.back().mergeLabel] = index;
        }
    };

    for (size_t i = 0; i < body.size(); ++i) {
        const Instruction& in = body[i];
        if (in.opcode == spv::OpLabel) {
            currentBlock = in.resultId;
            flow.blockLabel[currentBlock] = i;
            // Reaching a merge block closes its construct and any left open inside it.
            auto closing = std::find_if(open.begin(), open.end(), [&](int c) {
                return flow.constructs[static_cast<size_t>(c)].mergeLabel == currentBlock;
            });
            if (closing != open.end()) {
                for (auto it = closing; it != open.end(); ++it) flow.constructs[static_cast<size_t>(*it)].end = i;
                open.erase(closing, open.end());
            }
        }
        flow.innermost[i] = open.empty() ? -1 : open.back();
        if (isBlockTerminator(in.opcode)) flow.blockTerminator[currentBlock] = i;

        switch (in.opcode) {
        case spv::OpSelectionMerge:
        case spv::OpLoopMerge:
            pending = PendingMerge{true, in.opcode, label(module.operand(in, 0)), i};
            break;
        case spv::OpBranch:
            if (pending && pending->opcode == spv::OpLoopMerge) {
                FlowConstruct loop{ConstructKind::Loop, pending->at, pending->mergeLabel, {}, false, 0, 0, -1, i, 0};
                add(std::move(loop), true);
            }
            pending.reset();
            break;
        case spv::OpBranchConditional: {
            const uint32_t condition = module.operand(in, 0);
            module.require(condition, "branch condition");
            const uint32_t whenTrue = label(module.operand(in, 1)), whenFalse = label(module.operand(in, 2));
            if (pending && pending->opcode == spv::OpLoopMerge) {
                add({ConstructKind::Loop, pending->at, pending->mergeLabel, {condition}, false, 0, 0, -1, i, 0}, true);
            } else if (pending) {
                const uint32_t merge = pending->mergeLabel;
                const bool discardIdiom = (whenTrue == merge && discardBlocks.contains(whenFalse)) ||
                                          (whenFalse == merge && discardBlocks.contains(whenTrue));
                if (discardIdiom) {
                    ++flow.discardIdioms; // texkill: costed where the OpKill is
                } else {
                    const bool hasElse = whenTrue != merge && whenFalse != merge;
                    add({ConstructKind::Selection, pending->at, merge, {condition}, hasElse, 0, 0, -1, i, 0}, true);
                }
            } else {
                FlowConstruct* loop = innermostLoop();
                const bool exitsLoop = loop && (whenTrue == loop->mergeLabel || whenFalse == loop->mergeLabel);
                if (loop && exitsLoop && loop->conditions.empty()) {
                    loop->conditions.push_back(condition); // the loop's own test
                } else {
                    if (loop) loop->conditions.push_back(condition);
                    add({ConstructKind::ConditionalBreak, i, 0, {condition}, false, 0, 0, -1, i, i}, false);
                }
            }
            pending.reset();
            break;
        }
        case spv::OpSwitch: {
            const uint32_t selector = module.operand(in, 0);
            module.require(selector, "switch selector");
            if (module.operandCount(in) < 2) throw InvalidSpirv("OpSwitch without a default target");
            label(module.operand(in, 1));
            const uint32_t cases = (module.operandCount(in) - 2) / 2;
            const uint32_t merge = pending ? pending->mergeLabel : 0;
            add({ConstructKind::Switch, pending ? pending->at : i, merge, {selector}, false, cases, 0, -1, i, 0},
                pending.active);
            pending.reset();
            break;
        }
        default:
            if (isBlockTerminator(in.opcode)) pending.reset();
            break;
        }
    }
    return flow;
}

} // namespace sw::tiers
