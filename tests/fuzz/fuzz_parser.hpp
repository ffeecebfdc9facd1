#pragma once
// What every parser target asserts: any bytes give a parsed value or the parser's own
// error. Another exception escapes to libFuzzer, which reports it as a crash.
#include <cstdint>
#include <string_view>

namespace sw::fuzz {

template <typename Error, typename Parse>
int parsedOrRefused(const uint8_t* data, std::size_t size, Parse parse) {
    try {
        parse(std::string_view(reinterpret_cast<const char*>(data), size));
    } catch (const Error&) {
    }
    return 0;
}

} // namespace sw::fuzz
