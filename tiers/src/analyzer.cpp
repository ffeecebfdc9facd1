#include "sw/tiers/analyzer.hpp"

#include "control_flow.hpp"
#include "resource_usage.hpp"
#include "spirv_names.hpp"
#include "spirv_operands.hpp"
#include "sw/tiers/slot_costs.hpp"
#include "temporaries.hpp"
#include "value_flow.hpp"

#include <spirv/unified1/spirv.hpp>

#include <algorithm>
#include <map>
#include <optional>
#include <string>

namespace sw::tiers {
namespace {

constexpr uint32_t kGradImageOperand = 0x4; // ImageOperandsGradMask

uint32_t executionModelOf(Stage stage) {
    switch (stage) {
    case Stage::Vertex: return spv::ExecutionModelVertex;
    case Stage::Fragment: return spv::ExecutionModelFragment;
    case Stage::Compute: return spv::ExecutionModelGLCompute;
    }
    return spv::ExecutionModelFragment;
}

// Something counted against a limit, and the body instruction where it first went over.
struct Tally {
    uint32_t used = 0;
    std::optional<size_t> firstAt;   // first occurrence
    std::optional<size_t> crossedAt; // where `used` first exceeded the limit
    std::string example;             // what was first seen (an opcode name)

    void add(uint32_t amount, size_t at, uint32_t limit, const std::string& what = {}) {
        if (amount == 0) return;
        if (!firstAt) {
            firstAt = at;
            example = what;
        }
        used = used > kUnlimited - amount ? kUnlimited : used + amount;
        if (!crossedAt && used > limit) crossedAt = at;
    }
};

class Analysis {
public:
    Analysis(const SpirvModule& module, Stage stage, Tier tier)
        : module_(module), stage_(stage), tier_(tier), limits_(limitsFor(tier, stage)) {}

    Report run() {
        report_.tier = tier_;
        report_.stage = stage_;
        report_.model = std::string(modelName(tier_, stage_));
        report_.limits = limits_;

        body_ = module_.functionBody(entryFunction());
        operands_.reserve(body_.size());
        for (const Instruction& in : body_) operands_.push_back(valueOperands(module_, in));
        countUses();
        flow_ = analyzeControlFlow(module_, body_);
        values_ = analyzeValueFlow(module_, body_, operands_, flow_);
        roles_.assign(body_.size(), RegisterRole::None);

        for (size_t i = 0; i < body_.size(); ++i) costInstruction(i);
        costFlowControl();
        checkBudgets();
        checkResources();
        checkTemporaries();
        return std::move(report_);
    }

private:
    uint32_t entryFunction() const {
        const EntryPoint* chosen = nullptr;
        for (const EntryPoint& entry : module_.entryPoints())
            if (entry.executionModel == executionModelOf(stage_) && (!chosen || entry.name == "main")) chosen = &entry;
        if (!chosen)
            throw InvalidSpirv("the module has no " + std::string(stageName(stage_)) + " entry point");
        return chosen->functionId;
    }

    void countUses() {
        uses_.assign(module_.bound(), 0);
        lastUser_.assign(module_.bound(), 0);
        for (size_t i = 0; i < body_.size(); ++i)
            for (uint32_t id : operands_[i]) {
                ++uses_[id];
                lastUser_[id] = i;
            }
    }

    // --- Per-instruction costs -------------------------------------------------------

    struct Lookup {
        const SlotCost* cost = nullptr;
        std::string name;
        bool nonSemantic = false;
    };

    Lookup lookup(const Instruction& in) const {
        if (in.opcode != spv::OpExtInst) return {coreInstructionCost(in.opcode), opcodeName(in.opcode), false};
        const std::string set = module_.extInstSetName(module_.operand(in, 0));
        const uint32_t instruction = module_.operand(in, 1);
        if (set == "GLSL.std.450") return {glslStd450Cost(instruction), "GLSL.std.450 " + glslStd450Name(instruction), false};
        if (set.rfind("NonSemantic.", 0) == 0) return {nullptr, set, true}; // debug info: no code
        return {nullptr, "OpExtInst " + set + " " + std::to_string(instruction), false};
    }

    uint32_t componentCount(uint32_t typeId) const {
        const Instruction& type = module_.require(typeId, "type");
        return type.opcode == spv::OpTypeVector ? module_.operand(type, 1) : 1;
    }

    bool isIntegerType(uint32_t typeId) const {
        const Instruction* type = module_.definition(typeId);
        if (type && type->opcode == spv::OpTypeVector) type = module_.definition(module_.operand(*type, 0));
        return type && type->opcode == spv::OpTypeInt;
    }

    bool isFusedMultiply(size_t i) const {
        const Instruction& in = body_[i];
        if (in.opcode != spv::OpFMul && in.opcode != spv::OpVectorTimesScalar) return false;
        if (uses_[in.resultId] != 1) return false;
        const uint32_t user = body_[lastUser_[in.resultId]].opcode;
        return user == spv::OpFAdd || user == spv::OpFSub;
    }

    // Slots of one instruction under its cost rule, and whether that form needs ps2.0 functions.
    std::pair<uint32_t, bool> slotsOf(const SlotCost& cost, size_t i) const {
        const Instruction& in = body_[i];
        const std::vector<uint32_t>& args = operands_[i];
        const bool sm3 = tier_ == Tier::PS30 && stage_ != Stage::Compute;
        switch (cost.rule) {
        case CostRule::Fixed: return {cost.slots, cost.needsSm2};
        case CostRule::ConstantDivisor:
            if (args.size() > 1 && module_.isConstant(args[1])) return {cost.constantSlots, false};
            return {cost.slots, cost.needsSm2};
        case CostRule::ConstantEdges:
            if (args.size() > 1 && module_.isConstant(args[0]) && module_.isConstant(args[1]))
                return {cost.constantSlots, false};
            return {cost.slots, cost.needsSm2};
        case CostRule::SaturateBounds:
            if (args.size() > 2 && module_.isConstantEqualTo(args[1], 0.0) && module_.isConstantEqualTo(args[2], 1.0))
                return {cost.constantSlots, false};
            return {cost.slots, cost.needsSm2};
        case CostRule::Ps1xSlots:
            return {tier_ == Tier::PS11 && stage_ == Stage::Fragment ? cost.constantSlots : cost.slots, cost.needsSm2};
        case CostRule::Sm3Slots:
            if (!sm3) return {cost.slots, cost.needsSm2};
            if (isImageSample(in.opcode) && (imageOperandsMask(module_, in) & kGradImageOperand))
                return {flowControlCosts().gradientSampleSm3Slots, cost.needsSm2};
            return {cost.constantSlots, cost.needsSm2};
        case CostRule::PerResultComponent: return {cost.slots * componentCount(in.resultType), cost.needsSm2};
        case CostRule::PerResultColumn:
        case CostRule::PerResultElement: {
            const Instruction& matrix = module_.require(in.resultType, "result type");
            if (matrix.opcode != spv::OpTypeMatrix) throw InvalidSpirv(opcodeName(in.opcode) + " without a matrix result");
            const uint32_t columns = module_.operand(matrix, 1);
            const uint32_t rows = cost.rule == CostRule::PerResultElement ? componentCount(module_.operand(matrix, 0)) : 1;
            return {cost.slots * columns * rows, cost.needsSm2};
        }
        }
        return {cost.slots, cost.needsSm2};
    }

    bool insideVaryingFlow(size_t i) const {
        for (int c = flow_.innermost[i]; c >= 0; c = flow_.constructs[static_cast<size_t>(c)].parent) {
            const FlowConstruct& construct = flow_.constructs[static_cast<size_t>(c)];
            for (uint32_t condition : construct.conditions)
                if (values_.varying[condition]) return true;
        }
        return false;
    }

    void costInstruction(size_t i) {
        const Instruction& in = body_[i];
        const Lookup found = lookup(in);
        if (found.nonSemantic) return;
        if (!found.cost) {
            if (stage_ == Stage::Compute) {
                // No Direct3D 9 model to reject against: count one slot and say so.
                arithmetic_.add(1, i, limits_.arithmeticSlots);
                total_.add(1, i, limits_.totalSlots);
                report_.slots.arithmetic += 1;
                note(found.name + " has no slot cost; counted as 1 arithmetic slot");
            } else {
                unknown_[found.name].add(1, i, 0);
            }
            if (in.resultId != 0) roles_[i] = RegisterRole::Register;
            return;
        }
        const SlotCost& cost = *found.cost;
        auto [slots, needsSm2] = slotsOf(cost, i);
        const bool fused = isFusedMultiply(i);
        if (fused) {
            slots = 0;
            ++report_.fusedMultiplyAdds;
        }

        CostKind kind = cost.kind;
        if (in.opcode == spv::OpSelect && isIntegerType(in.resultType)) kind = CostKind::Integer;
        // Vertex shaders index constant arrays through the address register a0 (vs1.1's
        // mova): a float-to-int conversion used only as such an index is that mova.
        if (kind == CostKind::Integer && stage_ == Stage::Vertex && loadsAddressRegister(i)) kind = CostKind::Arithmetic;
        if (kind == CostKind::Integer) {
            ++report_.integerOps;
            if (limits_.integers == IntegerUse::LoopCountersOnly && cost.loopCounter) {
                slots = 0; // aL: loop/endloop step and test it
            } else if (limits_.integers != IntegerUse::Any) {
                integers_.add(1, i, 0, found.name);
            }
        }
        if (kind == CostKind::Derivative) {
            ++report_.derivatives;
            derivatives_.add(1, i, limits_.derivatives);
        }
        if (needsSm2) {
            const std::string name = cost.name;
            if (std::find(report_.sm2Functions.begin(), report_.sm2Functions.end(), name) == report_.sm2Functions.end())
                report_.sm2Functions.push_back(name);
            if (!limits_.rcpRsqFunctions) sm2_[name].add(1, i, 0);
        }
        if (isImageSample(in.opcode)) checkSample(i);
        // Without flow control at all (ps1.1, ps2.0) the flow-control violation says it already.
        if ((isImplicitLodSample(in.opcode) || kind == CostKind::Derivative) && !limits_.implicitLodInVaryingFlow &&
            limits_.flowControlConstructs > 0 && insideVaryingFlow(i))
            implicitLodInVaryingFlow_.add(1, i, 0);

        if (kind == CostKind::Texture) {
            texture_.add(slots, i, limits_.textureSlots);
            report_.slots.texture += slots;
        } else if (kind != CostKind::Free && kind != CostKind::FlowControl) {
            arithmetic_.add(slots, i, limits_.arithmeticSlots);
            report_.slots.arithmetic += slots;
        }
        total_.add(slots, i, limits_.totalSlots);

        if (in.resultId != 0) roles_[i] = roleOf(i, slots, fused, kind);
    }

    // A float-to-int conversion whose every use is an index (not the base) of an access
    // chain into uniform or push-constant memory.
    bool loadsAddressRegister(size_t i) const {
        const Instruction& in = body_[i];
        if (in.opcode != spv::OpConvertFToS && in.opcode != spv::OpConvertFToU) return false;
        bool used = false;
        for (size_t j = 0; j < body_.size(); ++j) {
            const auto& uses = operands_[j];
            for (size_t k = 0; k < uses.size(); ++k) {
                if (uses[k] != in.resultId) continue;
                const bool chain = body_[j].opcode == spv::OpAccessChain || body_[j].opcode == spv::OpInBoundsAccessChain;
                if (!chain || k == 0) return false;
                const std::optional<uint32_t> storage = module_.storageClassOfVariable(rootVariable(module_, uses[0]));
                if (storage != spv::StorageClassUniform && storage != spv::StorageClassPushConstant) return false;
                used = true;
            }
        }
        return used;
    }

    // Whether a result takes a temporary register (temporaries.hpp).
    RegisterRole roleOf(size_t i, uint32_t slots, bool fused, CostKind kind) const {
        const Instruction& in = body_[i];
        if (in.opcode == spv::OpPhi && isIntegerType(in.resultType)) return RegisterRole::None; // aL
        if (in.opcode == spv::OpPhi || in.opcode == spv::OpVariable) return RegisterRole::Register;
        if (in.opcode == spv::OpLoad) {
            const std::optional<uint32_t> storage =
                module_.storageClassOfVariable(rootVariable(module_, operands_[i].at(0)));
            const bool localMemory = storage == spv::StorageClassFunction || storage == spv::StorageClassPrivate;
            return localMemory ? RegisterRole::Alias : RegisterRole::None; // v#, t#, c#, s# otherwise
        }
        if (fused) return RegisterRole::Alias;
        // ps1.x `tex` writes a texture register t#, not a temporary r#; the texture
        // slot limit already bounds how many there are.
        if (tier_ == Tier::PS11 && stage_ == Stage::Fragment && isImageSample(in.opcode)) return RegisterRole::None;
        if (slots > 0) return RegisterRole::Register;
        if (kind == CostKind::Integer) return RegisterRole::None; // a free loop counter lives in aL
        return RegisterRole::Alias;
    }

    void checkSample(size_t i) {
        const Instruction& in = body_[i];
        ++report_.textureReads;
        textureReads_.add(1, i, limits_.textureReads);
        const uint32_t level = values_.textureLevel[in.resultId];
        dependent_.used = std::max(dependent_.used, level);
        if (!dependent_.crossedAt && level > limits_.dependentReadLevels) dependent_.crossedAt = i;
        if (limits_.coordinatesMustBeInterpolants && !isUnmodifiedInterpolant(module_, operands_[i].at(1)))
            computedCoordinates_.add(1, i, 0);
        if (limits_.explicitLodOnly && isImplicitLodSample(in.opcode)) implicitLodReads_.add(1, i, 0);
    }

    void costFlowControl() {
        const FlowControlCosts& costs = flowControlCosts();
        for (const FlowConstruct& construct : flow_.constructs) {
            uint32_t slots = 0;
            std::string what;
            switch (construct.kind) {
            case ConstructKind::Selection:
                slots = costs.ifSlots + costs.endifSlots + (construct.hasElse ? costs.elseSlots : 0);
                what = "if";
                break;
            case ConstructKind::Loop:
                slots = costs.loopSlots + costs.endloopSlots;
                what = "loop";
                break;
            case ConstructKind::Switch:
                slots = construct.caseCount * (costs.ifSlots + costs.endifSlots) + costs.elseSlots;
                what = "switch";
                break;
            case ConstructKind::ConditionalBreak:
                slots = costs.breakSlots;
                what = "conditional break";
                break;
            }
            report_.slots.flowControl += slots;
            total_.add(slots, construct.at, limits_.totalSlots);
            flowConstructs_.add(1, construct.at, limits_.flowControlConstructs, what);
            if (!nesting_.crossedAt && construct.nesting > limits_.flowControlNesting) nesting_.crossedAt = construct.at;
        }
        report_.flowControl = !flow_.constructs.empty();
        report_.flowControlNesting = flow_.maxNesting;
        nesting_.used = flow_.maxNesting;
        report_.dependentDepth = values_.maxSampleLevel;
        report_.dependentDepthUnbounded = values_.unbounded;
    }

    // --- Violations ------------------------------------------------------------------

    void note(const std::string& text) {
        if (std::find(report_.notes.begin(), report_.notes.end(), text) == report_.notes.end())
            report_.notes.push_back(text);
    }

    void violate(const std::string& rule, uint32_t used, uint32_t allowed, std::optional<size_t> at,
                 std::string message = {}) {
        Violation v;
        v.rule = rule;
        v.used = used;
        v.allowed = allowed;
        v.message = message.empty() ? std::to_string(used) + " " + rule + ", at most " + std::to_string(allowed)
                                    : std::move(message);
        if (at) {
            // The nearest instruction at or before `at` that carries a source line.
            for (size_t i = *at + 1; i-- > 0;) {
                if (body_[i].line != 0) {
                    v.line = body_[i].line;
                    v.file = module_.fileName(body_[i].fileStringId);
                    break;
                }
            }
        }
        report_.violations.push_back(std::move(v));
    }

    void checkLimit(const std::string& rule, const Tally& tally, uint32_t limit, const std::string& suffix = {}) {
        if (tally.used <= limit) return;
        std::string message = std::to_string(tally.used) + " " + rule;
        if (!tally.example.empty()) message += " (" + tally.example + ")";
        message += ", at most " + std::to_string(limit) + suffix;
        violate(rule, tally.used, limit, tally.crossedAt ? tally.crossedAt : tally.firstAt, message);
    }

    void checkBudgets() {
        for (const auto& [name, tally] : unknown_)
            violate(name + " has no slot cost", tally.used, 0, tally.firstAt, name + " has no slot cost");
        checkLimit("arithmetic slots", arithmetic_, limits_.arithmeticSlots);
        checkLimit("texture slots", texture_, limits_.textureSlots);
        checkLimit("instruction slots", total_, limits_.totalSlots);
        for (const std::string& name : report_.sm2Functions) {
            const auto found = sm2_.find(name);
            if (found == sm2_.end()) continue;
            violate("function " + name, found->second.used, 0, found->second.firstAt,
                    name + " needs rcp/rsq, exp/log or sincos, which " + report_.model + " lacks (" +
                        std::to_string(found->second.used) + (found->second.used == 1 ? " use)" : " uses)"));
        }
        checkLimit("integer instructions", integers_, 0,
                   limits_.integers == IntegerUse::LoopCountersOnly ? " (integers are loop counters only)" : "");
        checkLimit("flow-control constructs", flowConstructs_, limits_.flowControlConstructs);
        if (limits_.flowControlConstructs > 0) // without flow control, nesting says nothing new
            checkLimit("levels of flow-control nesting", nesting_, limits_.flowControlNesting);
        checkLimit("derivatives", derivatives_, limits_.derivatives);
        checkLimit("implicit-LOD samples or derivatives inside non-uniform flow control", implicitLodInVaryingFlow_, 0);
        checkLimit("texture reads", textureReads_, limits_.textureReads);
        checkLimit("implicit-LOD texture reads", implicitLodReads_, 0, " (texldl only)");
        checkLimit("computed texture coordinates", computedCoordinates_, 0,
                   " (" + report_.model + " samples at an interpolant, swizzled at most)");
        if (values_.unbounded && limits_.dependentReadLevels != kUnlimited) {
            violate("dependent read levels", dependent_.used, limits_.dependentReadLevels, dependent_.crossedAt,
                    "unbounded dependent texture reads (a sample feeds its own coordinate around a loop), at most " +
                        std::to_string(limits_.dependentReadLevels) + " levels");
        } else if (dependent_.used > limits_.dependentReadLevels) {
            violate("dependent read levels", dependent_.used, limits_.dependentReadLevels, dependent_.crossedAt,
                    std::to_string(dependent_.used) + " levels of dependent texture reads, at most " +
                        std::to_string(limits_.dependentReadLevels));
        }
    }

    void checkResourceLimit(const std::string& rule, const std::vector<RegisterUse>& uses, uint32_t limit,
                            uint32_t& reported) {
        Tally tally;
        for (const RegisterUse& use : uses) tally.add(use.registers, use.at, limit);
        reported = tally.used;
        checkLimit(rule, tally, limit);
    }

    void checkResources() {
        const ResourceUsage usage = analyzeResourceUsage(module_, body_, operands_, stage_);
        checkResourceLimit(stage_ == Stage::Vertex ? "vertex inputs" : "interpolants", usage.inputs, limits_.inputs,
                           report_.interpolants);
        checkResourceLimit("uniform vec4 constants", usage.uniformVectors, limits_.uniformVectors,
                           report_.uniformVectors);
        checkResourceLimit("samplers", usage.samplers, limits_.samplers, report_.samplers);
        uint32_t storageBuffers = 0;
        checkResourceLimit("storage buffers", usage.storageBuffers, limits_.storageBuffers, storageBuffers);
    }

    void checkTemporaries() {
        const TemporaryEstimate estimate = estimateTemporaries(module_, body_, operands_, roles_, flow_);
        report_.temporaries = estimate.registers;
        if (estimate.registers > limits_.temporaries)
            violate("temporaries", estimate.registers, limits_.temporaries, estimate.at,
                    std::to_string(estimate.registers) + " temporaries live at once (estimate), at most " +
                        std::to_string(limits_.temporaries));
    }

    const SpirvModule& module_;
    Stage stage_;
    Tier tier_;
    const StageLimits& limits_;
    Report report_;

    std::span<const Instruction> body_;
    std::vector<std::vector<uint32_t>> operands_;
    std::vector<uint32_t> uses_;
    std::vector<size_t> lastUser_;
    ControlFlow flow_;
    ValueFlow values_;
    std::vector<RegisterRole> roles_;

    Tally arithmetic_, texture_, total_, integers_, derivatives_, implicitLodInVaryingFlow_, textureReads_,
        implicitLodReads_, computedCoordinates_, flowConstructs_, nesting_, dependent_;
    std::map<std::string, Tally> unknown_, sm2_;
};

} // namespace

const char* verdictName(Verdict verdict) { return verdict == Verdict::Fits ? "fits" : "exceeds"; }

Report analyze(std::span<const uint32_t> spirv, Stage stage, Tier tier) {
    const SpirvModule module(spirv);
    return Analysis(module, stage, tier).run();
}

} // namespace sw::tiers
