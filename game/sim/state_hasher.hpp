#pragma once
// StateHasher: FNV-1a (64-bit) over a canonical byte stream. Values are fed one by one
// in a fixed order, integers as little-endian bytes and floats by bit pattern, never as
// raw structs: padding bytes are indeterminate and would make equal states hash apart.
#include <glm/vec2.hpp>

#include <cstdint>
#include <string_view>

namespace sw::game {

class StateHasher {
public:
    void addU64(std::uint64_t value);
    void addU32(std::uint32_t value);
    void addI32(std::int32_t value) { addU32(static_cast<std::uint32_t>(value)); }
    void addBool(bool value) { addByte(value ? 1u : 0u); }
    // -0 is hashed as +0 and every NaN as one quiet NaN: they compare equal in play.
    void addFloat(float value);
    void addVec2(glm::vec2 value) { addFloat(value.x); addFloat(value.y); }
    void addString(std::string_view text);

    std::uint64_t value() const { return hash_; }

private:
    void addByte(std::uint8_t byte);
    std::uint64_t hash_ = 0xcbf29ce484222325ULL; // FNV-1a 64 offset basis
};

} // namespace sw::game
