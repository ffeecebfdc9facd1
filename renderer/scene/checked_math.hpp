#pragma once
// Overflow-checked 64-bit size arithmetic. Every size derived from a count in the
// file goes through these, so a hostile count cannot wrap around and pass a check.
#include <cstdint>
#include <optional>

namespace sw::scene::detail {

inline std::optional<uint64_t> checkedAdd(uint64_t a, uint64_t b) {
    uint64_t sum = 0;
    if (__builtin_add_overflow(a, b, &sum)) return std::nullopt;
    return sum;
}

inline std::optional<uint64_t> checkedMul(uint64_t a, uint64_t b) {
    uint64_t product = 0;
    if (__builtin_mul_overflow(a, b, &product)) return std::nullopt;
    return product;
}

} // namespace sw::scene::detail
