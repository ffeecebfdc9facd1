#pragma once
// Text for people: an fxc-style summary of a Report and one line per violation.
#include "sw/tiers/report.hpp"

#include <string>
#include <string_view>

namespace sw::tiers {

// "approximately 9 instruction slots used (1 texture, 8 arithmetic)", then one line per
// figure with its limit, then the verdict. Ends with a newline.
std::string formatSummary(const Report& report, std::string_view shaderName);

// "shaders/lit.frag:42 [ps2.0] 77 arithmetic slots, at most 64". The file is the one
// the debug line names, else `shaderName`; without a line, "FILE [ps2.0] ...".
std::string formatViolation(const Violation& violation, std::string_view model, std::string_view shaderName);

// A limit for display: the number, or "unlimited".
std::string formatLimit(uint32_t limit);

} // namespace sw::tiers
