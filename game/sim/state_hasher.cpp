#include "sim/state_hasher.hpp"

#include <bit>
#include <cmath>
#include <limits>

namespace sw::game {

void StateHasher::addByte(std::uint8_t byte) {
    hash_ ^= byte;
    hash_ *= 0x100000001b3ULL; // FNV-1a 64 prime
}

void StateHasher::addU64(std::uint64_t value) {
    for (int shift = 0; shift < 64; shift += 8) addByte(static_cast<std::uint8_t>(value >> shift));
}

void StateHasher::addU32(std::uint32_t value) {
    for (int shift = 0; shift < 32; shift += 8) addByte(static_cast<std::uint8_t>(value >> shift));
}

void StateHasher::addFloat(float value) {
    if (std::isnan(value)) value = std::numeric_limits<float>::quiet_NaN();
    if (value == 0.0f) value = 0.0f;
    addU32(std::bit_cast<std::uint32_t>(value));
}

void StateHasher::addString(std::string_view text) {
    addU32(static_cast<std::uint32_t>(text.size()));
    for (char c : text) addByte(static_cast<std::uint8_t>(c));
}

} // namespace sw::game
