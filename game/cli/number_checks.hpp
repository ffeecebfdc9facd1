#pragma once
// Checks on numeric flags that CLI11 does not make: CLI::Range lets "nan" through, since
// it fails both of its comparisons.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdlib>
#include <string>

namespace sw::game {

inline CLI::Validator finiteNumber() {
    return CLI::Validator(
        [](const std::string& text) {
            return std::isfinite(std::strtod(text.c_str(), nullptr)) ? std::string() : "not a number: " + text;
        },
        "FINITE");
}

} // namespace sw::game
