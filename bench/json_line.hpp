#pragma once
// One flat JSON object on one line: what `swbench --json` prints per setting.
#include <string>

namespace sw::bench {

class JsonLine {
public:
    JsonLine& add(const std::string& key, const std::string& value);
    JsonLine& add(const std::string& key, double value); // non-finite values become null
    JsonLine& add(const std::string& key, long long value);
    JsonLine& addBool(const std::string& key, bool value); // named apart: a string literal would pick bool
    JsonLine& addNull(const std::string& key);             // a figure that does not apply to this row
    std::string str() const { return "{" + body_ + "}"; }

private:
    void key(const std::string& name);
    std::string body_;
};

} // namespace sw::bench
