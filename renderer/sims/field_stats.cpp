#include "field_stats.hpp"

#include "fixed_point.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace sw::sims {

double totalMass(const std::vector<double>& amounts) {
    double sum = 0.0;
    for (double a : amounts) sum += a;
    return sum;
}

double totalMass(const std::vector<float>& amounts) {
    double sum = 0.0;
    for (float a : amounts) sum += static_cast<double>(a);
    return sum;
}

uint64_t totalSteps(const std::vector<uint32_t>& fixedAmounts) {
    uint64_t sum = 0;
    for (uint32_t a : fixedAmounts) sum += a;
    return sum;
}

double totalMass(const std::vector<uint32_t>& fixedAmounts) {
    return static_cast<double>(totalSteps(fixedAmounts)) / kFixedOne;
}

double minValue(const std::vector<double>& amounts) {
    double lowest = std::numeric_limits<double>::infinity();
    for (double a : amounts) lowest = std::isnan(a) ? a : std::min(lowest, a); // a NaN must show, not hide
    return lowest;
}

double relativeL1(const std::vector<double>& amounts, const std::vector<double>& reference) {
    if (amounts.size() != reference.size()) throw std::invalid_argument("relativeL1: fields of different sizes");
    double difference = 0.0, norm = 0.0;
    for (size_t i = 0; i < amounts.size(); ++i) {
        difference += std::abs(amounts[i] - reference[i]);
        norm += std::abs(reference[i]);
    }
    return norm > 0.0 ? difference / norm : difference;
}

std::vector<double> toUnits(const std::vector<uint32_t>& fixedAmounts) {
    std::vector<double> units(fixedAmounts.size());
    std::transform(fixedAmounts.begin(), fixedAmounts.end(), units.begin(), fromFixed);
    return units;
}

std::vector<double> toUnits(const std::vector<float>& amounts) {
    return std::vector<double>(amounts.begin(), amounts.end());
}

} // namespace sw::sims
