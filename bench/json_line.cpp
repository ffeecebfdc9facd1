#include "json_line.hpp"

#include <cmath>
#include <cstdio>

namespace sw::bench {

void JsonLine::key(const std::string& name) {
    if (!body_.empty()) body_ += ", ";
    body_ += "\"" + name + "\": ";
}

JsonLine& JsonLine::add(const std::string& name, const std::string& value) {
    key(name);
    body_ += "\"" + value + "\""; // our values are identifiers: nothing to escape
    return *this;
}

JsonLine& JsonLine::add(const std::string& name, double value) {
    key(name);
    if (!std::isfinite(value)) {
        body_ += "null"; // JSON has no NaN or Inf
        return *this;
    }
    char text[32];
    std::snprintf(text, sizeof text, "%.9g", value);
    body_ += text;
    return *this;
}

JsonLine& JsonLine::add(const std::string& name, long long value) {
    key(name);
    body_ += std::to_string(value);
    return *this;
}

JsonLine& JsonLine::addBool(const std::string& name, bool value) {
    key(name);
    body_ += value ? "true" : "false";
    return *this;
}

JsonLine& JsonLine::addNull(const std::string& name) {
    key(name);
    body_ += "null";
    return *this;
}

} // namespace sw::bench
