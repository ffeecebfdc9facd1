#pragma once
// Measures of a blood field on the host, all in double precision.
#include <cstdint>
#include <vector>

namespace sw::sims {

double totalMass(const std::vector<double>& amounts);
double totalMass(const std::vector<float>& amounts);
// Exact: the steps are summed as integers, then converted to units once.
double totalMass(const std::vector<uint32_t>& fixedAmounts);
uint64_t totalSteps(const std::vector<uint32_t>& fixedAmounts);

double minValue(const std::vector<double>& amounts);
// sum |a - reference| / sum |reference|; 0 when both are all zero.
double relativeL1(const std::vector<double>& amounts, const std::vector<double>& reference);

std::vector<double> toUnits(const std::vector<uint32_t>& fixedAmounts);
std::vector<double> toUnits(const std::vector<float>& amounts);

} // namespace sw::sims
