#pragma once
// The --json form of a report: one object with exactly the keys docs/tiers.md lists.
#include "sw/tiers/report.hpp"

#include <string>

namespace sw::tierc {

std::string toJson(const tiers::Report& report);

} // namespace sw::tierc
