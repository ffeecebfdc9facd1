#include "sw/tiers/report_format.hpp"

#include <sstream>

namespace sw::tiers {
namespace {

void row(std::ostringstream& out, std::string_view label, uint32_t used, uint32_t limit, std::string_view note = {}) {
    out << "  " << label;
    for (size_t pad = label.size(); pad < 26; ++pad) out << ' ';
    out << used << " of " << formatLimit(limit);
    if (!note.empty()) out << "  " << note;
    out << '\n';
}

} // namespace

std::string formatLimit(uint32_t limit) { return limit == kUnlimited ? "unlimited" : std::to_string(limit); }

std::string formatSummary(const Report& report, std::string_view shaderName) {
    const StageLimits& limits = report.limits;
    std::ostringstream out;
    out << shaderName << " [" << report.model << "]: approximately " << report.slots.total()
        << " instruction slots used (" << report.slots.texture << " texture, " << report.slots.arithmetic
        << " arithmetic";
    if (report.slots.flowControl > 0) out << ", " << report.slots.flowControl << " flow control";
    out << ")\n";
    row(out, "arithmetic slots", report.slots.arithmetic, limits.arithmeticSlots,
        report.fusedMultiplyAdds > 0 ? std::to_string(report.fusedMultiplyAdds) + " mul+add fused into mad" : "");
    row(out, "texture slots", report.slots.texture, limits.textureSlots);
    row(out, "total slots", report.slots.total(), limits.totalSlots);
    row(out, "dependent read depth", report.dependentDepth, limits.dependentReadLevels,
        report.dependentDepthUnbounded ? "unbounded: a sample feeds its own coordinate in a loop" : "");
    row(out, report.stage == Stage::Vertex ? "vertex inputs" : "interpolants", report.interpolants, limits.inputs);
    row(out, "uniform vec4 constants", report.uniformVectors, limits.uniformVectors);
    row(out, "samplers", report.samplers, limits.samplers);
    row(out, "temporaries (estimate)", report.temporaries, limits.temporaries);
    out << "  flow control              "
        << (report.flowControl ? "yes, nesting " + std::to_string(report.flowControlNesting) : std::string("none"))
        << (limits.flowControlConstructs == 0 ? " (none allowed)" : "") << '\n';
    if (report.derivatives > 0) row(out, "derivatives", report.derivatives, limits.derivatives);
    if (report.integerOps > 0) out << "  integer instructions      " << report.integerOps << '\n';
    if (!report.sm2Functions.empty()) {
        out << "  rcp/rsq/exp/log functions ";
        for (size_t i = 0; i < report.sm2Functions.size(); ++i) out << (i ? ", " : "") << report.sm2Functions[i];
        out << (limits.rcpRsqFunctions ? "" : " (none allowed)") << '\n';
    }
    for (const std::string& note : report.notes) out << "  note: " << note << '\n';
    out << "  verdict: " << verdictName(report.verdict()) << '\n';
    return out.str();
}

std::string formatViolation(const Violation& violation, std::string_view model, std::string_view shaderName) {
    std::string text(violation.file.empty() ? shaderName : std::string_view(violation.file));
    if (violation.line) text += ":" + std::to_string(*violation.line);
    text += " [" + std::string(model) + "] " + violation.message;
    return text;
}

} // namespace sw::tiers
