#include "json_report.hpp"

#include <nlohmann/json.hpp>

namespace sw::tierc {

std::string toJson(const tiers::Report& report) {
    nlohmann::ordered_json violations = nlohmann::ordered_json::array();
    for (const tiers::Violation& violation : report.violations) {
        nlohmann::ordered_json item{{"rule", violation.rule}, {"used", violation.used}, {"allowed", violation.allowed}};
        if (violation.line) item["line"] = *violation.line;
        violations.push_back(std::move(item));
    }
    const nlohmann::ordered_json object{
        {"tier", std::string(tiers::tierName(report.tier))},
        {"stage", std::string(tiers::stageName(report.stage))},
        {"arithmetic_slots", report.slots.arithmetic},
        {"texture_slots", report.slots.texture},
        {"total_slots", report.slots.total()},
        {"dependent_depth", report.dependentDepth},
        {"flow_control", report.flowControl},
        {"interpolants", report.interpolants},
        {"constants", report.uniformVectors},
        {"samplers", report.samplers},
        {"verdict", tiers::verdictName(report.verdict())},
        {"violations", std::move(violations)},
    };
    return object.dump(2);
}

} // namespace sw::tierc
