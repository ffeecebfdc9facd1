#include "sim/rng.hpp"

namespace sw::game {

Pcg32::Pcg32(std::uint64_t seed, std::uint64_t stream) : increment_((stream << 1u) | 1u) {
    // The reference seeding sequence: one step, add the seed, one step.
    nextU32();
    state_ += seed;
    nextU32();
}

std::uint32_t Pcg32::nextU32() {
    const std::uint64_t old = state_;
    state_ = old * 6364136223846793005ULL + increment_;
    const auto xorshifted = static_cast<std::uint32_t>(((old >> 18u) ^ old) >> 27u);
    const auto rotation = static_cast<std::uint32_t>(old >> 59u);
    return (xorshifted >> rotation) | (xorshifted << ((32u - rotation) & 31u));
}

float Pcg32::nextUnit() {
    return static_cast<float>(nextU32() >> 8u) * (1.0f / 16777216.0f);
}

std::uint32_t Pcg32::nextBelow(std::uint32_t bound) {
    if (bound <= 1) return 0;
    // Reject the low values that would make some results more likely than others.
    const std::uint32_t threshold = (0u - bound) % bound;
    for (;;) {
        const std::uint32_t value = nextU32();
        if (value >= threshold) return value % bound;
    }
}

} // namespace sw::game
